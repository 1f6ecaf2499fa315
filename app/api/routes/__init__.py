"""One module per group of routes, mounted by ``app.main.create_app`` (``/v1/...`` under one
router with the API key's documentation and the common error bodies)."""
