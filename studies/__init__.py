"""Tolerance studies for the RailDrive FMU: parameter sweeps and Monte Carlo on Dask.

A study is a declarative TOML file (see studies/README.md). It is expanded into
independent runs, executed in batches by a reused FMU instance per worker, reduced to
per-run metrics (peak shaft moments, slips and slip work per km, motor energy per km),
written as Parquet/CSV, summarised per mechanism and plotted.
"""
