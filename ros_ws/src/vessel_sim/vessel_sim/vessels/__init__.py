"""The manifests of this package's vessels (vessel_sim/registry.py), one file each."""
