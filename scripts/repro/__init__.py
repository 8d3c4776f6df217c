"""The experiment runner behind scripts/reproduce.py (README, "Reproducing the results").

protocol (protocol.yaml): what the protocol is; plan: the runs a subset at a scale asks
for; runner, datasets: the steps; commands, supervision: the programs they start;
summary: results/summary.md and summary.csv; files: files and the clock; cli: the
command line."""
