"""dsm-symbolic: re-derive, decide and export the claims of sliding-mode control papers."""

__version__ = "0.1.0"
