"""Reliability: generated programs, verdict agreement, caches and daemon, laws, hostile numbers."""
