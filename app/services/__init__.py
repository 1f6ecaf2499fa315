"""Bridges between the HTTP layer and the physics package."""
