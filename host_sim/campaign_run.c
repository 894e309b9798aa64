/*
 * campaign_run.c -- the runs of one campaign block (campaign_run.h).
 */
#include "campaign_run.h"

#include <inttypes.h>
#include <stdio.h>
#include <string.h>

#include "output.h"

#define MSG_MAX 1024

/* Record every run of cfg failed with msg. */
static int all_failed(camp_block *b, const camp_run_cfg *cfg, const char *msg)
{
    size_t i;
    int rc = MIS_OK;
    for (i = 0; i < cfg->seed_count && rc == MIS_OK; ++i) {
        rc = camp_block_end_run(b, cfg->seed_first + (uint64_t)i, 0, msg);
    }
    return rc;
}

static void progress(const camp_run_cfg *cfg, const camp_block *b, size_t done)
{
    if (!cfg->quiet) {
        (void)fprintf(stderr, "igi-campaign-block: %lu of %lu runs flown, %lu ok\n",
                      (unsigned long)done, (unsigned long)cfg->seed_count,
                      (unsigned long)b->n_ok);
    }
}

/* Fly the runs on path p into b. */
static int fly_runs(camp_block *b, const camp_run_cfg *cfg, mission_path *p, char *err,
                    size_t errlen)
{
    mis_consumer cons[2];
    mission_opts o;
    size_t i;
    int d;
    mission_default_opts(&o);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        o.run_design[d] = cfg->design_on[d];
    }
    o.has_seed = 1;
    o.has_linearization = 1;
    o.linearization = cfg->lin;
    o.quiet = 1;
    o.path = p;
    camp_block_consumer(b, &cons[0]);
    if (cfg->extra != NULL) {
        cons[1] = *cfg->extra;
    }
    o.consumers = cons;
    o.n_consumers = cfg->extra != NULL ? 2u : 1u;
    for (i = 0; i < cfg->seed_count; ++i) {
        char msg[MSG_MAX], dir[OUT_PATH_MAX];
        int rc;
        o.seed = cfg->seed_first + (uint64_t)i;
        o.out_dir = NULL;
        if (cfg->run_dir != NULL) {
            int n = snprintf(dir, sizeof dir, "%s/seed_%" PRIu64, cfg->run_dir, o.seed);
            if (n < 0 || (size_t)n >= sizeof dir) {
                (void)snprintf(err, errlen, "--run-dir %s: path too long", cfg->run_dir);
                return CAMP_ERR_IO;
            }
            o.out_dir = dir;
        }
        msg[0] = '\0';
        rc = mission_run(cfg->sc, &o, NULL, msg, sizeof msg);
        if (rc == MIS_ERR_USAGE && cfg->run_dir != NULL) {
            (void)snprintf(err, errlen, "--run-dir %s: %s", cfg->run_dir, msg);
            return CAMP_ERR_IO;
        }
        if (rc != MIS_OK && !cfg->quiet) {
            (void)fprintf(stderr, "igi-campaign-block: seed %" PRIu64 " failed: %s\n", o.seed,
                          msg);
        }
        rc = camp_block_end_run(b, o.seed, rc == MIS_OK, msg);
        if (rc != MIS_OK) {
            (void)snprintf(err, errlen, "out of memory");
            return rc;
        }
        if ((i + 1) * 10u / cfg->seed_count > i * 10u / cfg->seed_count) {
            progress(cfg, b, i + 1);   /* every tenth of the block */
        }
    }
    return MIS_OK;
}

int camp_run_block(camp_block *b, const camp_run_cfg *cfg, char *err, size_t errlen)
{
    mission_path path;
    char msg[MSG_MAX];
    int rc;
    if (b == NULL) {
        return CAMP_ERR_ARG;
    }
    memset(b, 0, sizeof *b);
    if (cfg == NULL || cfg->sc == NULL || cfg->seed_count == 0) {
        (void)snprintf(err, errlen, "campaign block: no scenario or no seed");
        return CAMP_ERR_ARG;
    }
    rc = mission_path_make(&path, cfg->sc, msg, sizeof msg);
    if (rc != MIS_OK) {
        /* the scenario cannot be flown: every run failed, with its message */
        rc = camp_block_init(b, cfg->design_on, 0, cfg->seed_count);
        if (rc == MIS_OK) {
            rc = all_failed(b, cfg, msg);
        }
    } else {
        rc = camp_block_init(b, cfg->design_on, camp_cycles_max(&path, cfg->sc->meas_interval_s),
                             cfg->seed_count);
        if (rc == MIS_OK) {
            rc = fly_runs(b, cfg, &path, err, errlen);
        }
        mission_path_free(&path);
        if (rc != MIS_OK) {
            return rc;
        }
    }
    if (rc == CAMP_ERR_ARG) {
        (void)snprintf(err, errlen, "campaign block: no design to run");
    } else if (rc == CAMP_ERR_NOMEM) {
        (void)snprintf(err, errlen, "out of memory for %lu runs", (unsigned long)cfg->seed_count);
    }
    return rc;
}

void camp_run_meta(const camp_run_cfg *cfg, camp_block_meta *meta)
{
    memset(meta, 0, sizeof *meta);
    meta->scenario = cfg->scenario_path;
    meta->sets = cfg->sets;
    meta->n_sets = cfg->n_sets;
    meta->lin = cfg->lin;
    meta->seed_first = cfg->seed_first;
    meta->seed_count = cfg->seed_count;
    meta->pre_jam_start_s = cfg->sc->stats.pre_jam_start_s;
    meta->jam = cfg->sc->jam;
    meta->n_jam = cfg->sc->n_jam;
}
