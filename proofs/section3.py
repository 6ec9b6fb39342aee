"""Section III, chattering analysis for the static sliding manifold (SSM).

Its claims (the partially closed loop, the vanishing equivalent control, the HB sign convention)
are claims of ``paper/claims.toml`` (kinds ``state_space``, ``model_equation``,
``hb_equation``); no Python claim is left.
"""
