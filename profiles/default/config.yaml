# Applied by Snakemake to every run of this workflow (its "default" workflow profile), unless
# another one is given with --workflow-profile (the SLURM profile repeats these settings).
#
# rerun-incomplete: a run that was interrupted (Ctrl-C, a killed job, a lost node) leaves the
# jobs it had started marked incomplete. Every vbi output is written atomically (a temporary
# file, then a rename), so an interrupted job never leaves a partial file under its final
# name; its finished siblings are complete files, but Snakemake cannot know that. Rerunning
# those jobs makes `snakemake -j2 <target>` resume where it stopped instead of stopping with
# "IncompleteFilesException".
rerun-incomplete: true
#
# scheduler: greedy. Snakemake's default ("ilp") solves an integer program with CBC each time
# it picks jobs among the ready ones; with ~150 jobs on two cores that was measured to cost
# the main Snakemake process ~140 s of CPU in a 13-minute full run, CPU the solver jobs then
# lack. The greedy pick (highest priority first, here the longest solver jobs) needs none.
scheduler: greedy
