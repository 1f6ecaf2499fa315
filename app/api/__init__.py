"""HTTP layer: routers, dependencies and request/response schemas."""
