"""Deciding claims, stage by stage: prepare, expand, exact, sampling, walked, confirm; numeric and indices below."""
