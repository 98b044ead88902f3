"""hinfgen design: arm description -> CasADi derivation -> deterministic IR."""

__version__ = "0.1.0"
