"""Vessel models (one module each, imported only when a vessel's manifest names it:
vessel_sim/registry.py) and what they share (base.py)."""
