"""Generic service infrastructure: settings, compute pool, cache, jobs, errors, logging."""
