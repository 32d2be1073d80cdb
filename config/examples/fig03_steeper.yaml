# An override file: `snakemake -j2 TARGETS --configfile config/examples/fig03_steeper.yaml` merges it
# into config/config.yaml (keys given here replace those; the rest are kept).
# Figure 3 on a steeper slope, for a narrower channel and a coarser set of wall angles.
fig03:
  slope_deg: 28.0
  eps: 0.2
  zeta_w_deg: [0.0, 3.0, 6.0]
