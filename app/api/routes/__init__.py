"""One module per group of routes. Real routes (/v1/max-load, ...) are registered in
``app/api/router.py``."""
