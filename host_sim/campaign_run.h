/*
 * campaign_run.h -- the runs of one campaign block: seeds FIRST ..
 * FIRST + COUNT - 1 of a scenario, each exactly the igi-sim run
 * `--scenario FILE [--set ...] --seed k --linearization L --design ...`
 * (mission_run with those options), flown on one flight path made once
 * (mission_path), gathered by the block's consumer (campaign_stats.h).
 * A run that fails (the filter refuses, a covariance block that is not
 * positive definite, ...) is recorded with its message and the next one
 * flown; a scenario that cannot be flown at all (its path cannot be made)
 * records every run failed with the scenario's message.
 */
#ifndef IGI_SIM_CAMPAIGN_RUN_H
#define IGI_SIM_CAMPAIGN_RUN_H

#include <stddef.h>
#include <stdint.h>

#include "campaign_block.h"
#include "campaign_stats.h"
#include "mission.h"
#include "scenario.h"

typedef struct camp_run_cfg {
    const char *scenario_path;       /* as given (the header's "scenario") */
    const sim_scenario *sc;          /* loaded with the sets */
    const char *const *sets;         /* "KEY=VALUE" as given (header) */
    size_t n_sets;
    int design_on[MIS_N_DESIGNS];
    igi_linearization lin;
    uint64_t seed_first;
    size_t seed_count;
    const char *run_dir;             /* NULL: no per-run outputs; else igi-sim's
                                        outputs of seed k in RUN_DIR/seed_<k>/ */
    int quiet;                       /* 0: progress and failed runs on stderr */
    const mis_consumer *extra;       /* tests: one more consumer, after the
                                        block's (NULL: none) */
} camp_run_cfg;

/* Initialize b and fly every run of cfg into it (b is then freed by
 * camp_block_free, whatever the result).  Returns MIS_OK (every run
 * recorded, ok or failed), CAMP_ERR_ARG (NULL, no design, no seed),
 * CAMP_ERR_NOMEM, or CAMP_ERR_IO (a run's outputs under run_dir cannot be
 * written); message in err. */
int camp_run_block(camp_block *b, const camp_run_cfg *cfg, char *err, size_t errlen);

/* The header facts of cfg's block. */
void camp_run_meta(const camp_run_cfg *cfg, camp_block_meta *meta);

#endif /* IGI_SIM_CAMPAIGN_RUN_H */
