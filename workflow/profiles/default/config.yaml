# Local runs: Snakemake uses this profile by itself (it sits beside workflow/Snakefile).
# Two cores, as on the reference machine.
cores: 2
# Jobs are picked greedily, by priority: the default ILP scheduler starts the CBC solver each
# time it picks, and on two cores with no other resources it has nothing to choose between.
# A cold run took 201-223 s of CPU with greedy, 245-255 s with ILP (Snakemake's own process:
# 14-16 s against 26-27 s), alternating, on the same machine.
scheduler: greedy
# A killed run leaves its jobs marked incomplete; re-run them instead of stopping.
rerun-incomplete: true
# A job's shell command carries its arguments as JSON (adapter in workflow/rules/common.smk),
# up to 0.1 MB for the manifest: `snakemake -p` prints them.
printshellcmds: false
# A failing job's log is printed on the console, not only its path.
show-failed-logs: true
