# Local runs: Snakemake uses this profile by itself (it sits beside workflow/Snakefile).
# Two cores, as on the reference machine.
cores: 2
# A killed run leaves its jobs marked incomplete; re-run them instead of stopping.
rerun-incomplete: true
printshellcmds: true
# A failing job's log is printed on the console, not only its path.
show-failed-logs: true
