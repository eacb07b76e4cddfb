"""The reproduction campaign's Python parts (reproduction/README.md): the run lists of
each profile (runs.py), the steady-state tests and block bootstrap (steady.py), one
simulation (simulate.py), the compact stored results (store.py), the fits from stored
per-frame profiles (profile_fits.py), the analysis steps and the report (analysis.py).
Debian's python3 + numpy."""
