"""Plots of pdamp results files (docs/results-file.md), drawn with Debian's matplotlib, h5py and numpy.

`pdamp snapshot` runs `snapshot.py`; `results.py` reads the file layout for every plot.
"""
