# The controller's S-curve case one step denser: profiles/dst/dst.yaml at phi 0.58, run as
#   python -m stf.publish --out docs/results/dst_058 --tables periodic -- .venv/bin/snakemake \
#     results/micro/periodic/flow_curve_stress.csv results/figures/onset.png \
#     results/micro/periodic/controller_stability.csv --cores 2 --keep-going \
#     --configfile profiles/dst/dst.yaml profiles/dst/phi058.yaml
# (`make dst-058`, ~1.2 h on 2 cores, resumable). At phi 0.57 and friction coefficient 1 the
# stress-controlled curve is at the threshold of an S (docs/results/dst: the rate falls by ~12 %
# over a 7x rise of stress); a denser suspension moves it further in, as the Wyart-Cates picture
# has it (Mari et al., J. Rheol. 58, 1693, 2014: the S appears from phi ~0.56-0.58 at mu = 1).
periodic:
  solid_fractions: [0.58]
