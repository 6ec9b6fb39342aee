"""Model files: a user's loop described in TOML, read safely into a composed loop.

:mod:`.read` reads the file (``load_model``: the ``[smc]`` or ``[loop]`` table, parameters,
matrices, initial state) and checks every key and type; :mod:`.grammar` is the restricted
grammar of its values (exact numbers, expressions, matrices, transfer functions) with its size
limits; :mod:`.nonlinearity` reads the ``[nonlinearity]`` table into a switching element of
:mod:`dsm_symbolic.analysis.describing`.  The analysis of a loaded model (``dsm analyze``) is
:mod:`dsm_symbolic.analysis.analyze`.
"""
