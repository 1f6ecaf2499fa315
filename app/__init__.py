"""Web-service layer of the truck-crane load service (FastAPI app, compute pool, jobs)."""
