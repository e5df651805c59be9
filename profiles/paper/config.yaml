# The `paper` configuration as a Snakemake profile: production sizes (profiles/paper/paper.yaml,
# merged over config.yaml). Combine it with the SLURM workflow profile on a cluster:
#
#   snakemake -n --profile profiles/paper                                   # what would run
#   snakemake --profile profiles/paper --workflow-profile profiles/slurm    # submit to SLURM
configfile: profiles/paper/paper.yaml
