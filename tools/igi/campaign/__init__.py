"""Monte Carlo campaigns of igi-sim: a scenario, designs, linearizations, a seed range and a
grid of scenario overrides, flown by igi-campaign-block processes (locally or on Dask
distributed) and reduced, in a fixed order, into stats.json (docs/campaign.md).

Modules: definition (the campaign file and flags), plan (points, blocks), blockfile (the
worker's output format), task / execute / runner (running the blocks, resuming), reduce /
stats (the ordered reduction and the statistics), dist (chi-square, beta and t quantiles);
report and figures write the summary and the figures.
"""
