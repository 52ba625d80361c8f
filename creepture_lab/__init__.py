"""Creepture Lab: evolve CPG-driven modular crawlers (Creepture, 2014) in a browser lab."""

__version__ = "0.2.0"
