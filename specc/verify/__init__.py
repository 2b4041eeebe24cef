"""Verifying spec changes: semantic diff of two specs and stale-artifact checks (issue 8)."""
