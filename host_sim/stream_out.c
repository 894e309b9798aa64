/*
 * stream_out.c -- the filter input stream writer (stream_out.h).
 */
#include "stream_out.h"

#include <stdio.h>

static const char *lin_name(sim_linearization lin)
{
    return lin == SIM_LIN_LEGACY ? "legacy" : "best_estimate";
}

static igi_real R(double v)
{
    return (igi_real)v;
}

/* Header, the design line when exactly one design runs, the init record. */
static int stream_begin(void *ctx, const mis_run_info *info, char *err, size_t errlen)
{
    FILE *fp = ((stream_out *)ctx)->fp;
    const igi_nav_state *n0 = info->nav0;
    int n_on = 0, dd = 0, d;
    (void)err;
    (void)errlen;
    (void)fprintf(fp, "# filter input stream written by igi-sim "
                      "(docs/filter_inputs.md)\n");
    (void)fprintf(fp, "# scenario %s seed %llu linearization %s\n", info->sc->path,
                  (unsigned long long)info->seed, lin_name(info->lin));
    (void)fprintf(fp, "stream 1\n");
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (info->design_on[d]) {
            n_on++;
            dd = d;
        }
    }
    if (n_on == 1) {
        (void)fprintf(fp, "design %s linearization %s\n", mis_design_letter(dd),
                      lin_name(info->lin));
    }
    (void)fprintf(fp, "init %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                  (double)n0->t_s, (double)n0->lat_rad, (double)n0->lon_rad,
                  (double)n0->alt_ft, (double)n0->v_enu_fps[0], (double)n0->v_enu_fps[1],
                  (double)n0->v_enu_fps[2], (double)n0->wander_rad);
    return MIS_OK;
}

static int stream_sample(void *ctx, const mis_sample_rec *r, char *err, size_t errlen)
{
    FILE *fp = ((stream_out *)ctx)->fp;
    const igi_ins_sample *in = r->ins;
    (void)err;
    (void)errlen;
    if (in == NULL) {
        return MIS_OK; /* the first sample: the init record */
    }
    (void)fprintf(fp,
                  "ins %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g "
                  "%.17g\n",
                  (double)in->t_s, (double)in->dt_s, (double)in->lat_rad, (double)in->lon_rad,
                  (double)in->alt_ft, (double)in->v_enu_fps[0], (double)in->v_enu_fps[1],
                  (double)in->v_enu_fps[2], (double)in->dv_enu_fps[0],
                  (double)in->dv_enu_fps[1], (double)in->dv_enu_fps[2],
                  (double)in->wander_rad);
    return MIS_OK;
}

static void write_meas(FILE *fp, double t_s, const sim_meas *mz)
{
    igi_real pos[3], vel[3];
    int a;
    for (a = 0; a < 3; ++a) {
        pos[a] = R(mz->sat_pos_ft[a]);
        vel[a] = R(mz->sat_vel_fps[a]);
    }
    if (mz->type == MEAS_PR) {
        (void)fprintf(fp, "pr %.17g %d %.17g %.17g %.17g %.17g\n", (double)R(t_s), mz->sat_id,
                      (double)pos[0], (double)pos[1], (double)pos[2], (double)R(mz->value));
    } else {
        (void)fprintf(fp, "prr %.17g %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                      (double)R(t_s), mz->sat_id, (double)pos[0], (double)pos[1],
                      (double)pos[2], (double)vel[0], (double)vel[1], (double)vel[2],
                      (double)R(mz->value));
    }
}

/* Before the update: the time update; after: the measurements processed. */
static int stream_cycle(void *ctx, const mis_cycle_rec *r, char *err, size_t errlen)
{
    FILE *fp = ((stream_out *)ctx)->fp;
    size_t j;
    (void)err;
    (void)errlen;
    if (!r->after) {
        (void)fprintf(fp, "tu %.17g\n", (double)R(r->s->t_s));
        return MIS_OK;
    }
    for (j = 0; j < r->n_meas; ++j) {
        write_meas(fp, r->s->t_s, &r->meas[j]);
    }
    return MIS_OK;
}

void stream_out_consumer(stream_out *s, FILE *fp, mis_consumer *c)
{
    s->fp = fp;
    c->ctx = s;
    c->begin = stream_begin;
    c->sample = stream_sample;
    c->cycle = stream_cycle;
    c->end = NULL;
}
