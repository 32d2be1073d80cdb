"""Studies built on the models: the paper's tables (sweeps, comparison) and the questions beyond it
(X1–X4 claims, X5 unification, X6 validity).
"""
