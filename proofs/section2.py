"""Section II, Problem Statement: plant, reaching law, actuator.

Its three definitions (eq:system, eq:reaching_law, eq:actuator_SOL) are claims of
``paper/claims.toml`` (kinds ``state_space`` and ``model_equation``); no Python claim is left.
"""
