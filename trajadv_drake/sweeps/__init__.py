"""Sweeps: a base scenario, the keys to vary, every case run, resumable, with
its table and heat maps. Imports ``runs`` and below."""
