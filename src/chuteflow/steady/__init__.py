"""Steady uniform channel flow: the depth-averaged theory (§4) and the full μ(I)-rheology (§6)."""
