/*
 * stream_out.c -- the filter input stream consumer (stream_out.h): the
 * records the mission feeds its filters, written through the stream
 * library's writer (stream/include/igi_stream/writer.h), which owns the text.
 */
#include "stream_out.h"

#include <stdio.h>

#include "igi_stream/writer.h"

static igi_real R(double v)
{
    return (igi_real)v;
}

static int io_fail(stream_status st, char *err, size_t errlen)
{
    const char *why = "record refused by the writer";
    if (st == STREAM_ERR_IO) {
        why = "write failed";
    } else if (st == STREAM_ERR_VALUE) {
        why = "a value no reader accepts (not finite or out of range, or a newline "
              "in the header)";
    }
    (void)snprintf(err, errlen, "filter input stream: %s", why);
    return MIS_ERR_RUN;
}

/* Header, the design line when exactly one design runs, the init record. */
static int stream_begin(void *ctx, const mis_run_info *info, char *err, size_t errlen)
{
    FILE *fp = ((stream_out *)ctx)->fp;
    const igi_linearization lin = info->lin;
    char line[SIM_PATH_MAX + 128]; /* the path, seed and word */
    int n_on = 0, dd = 0, d;
    stream_status st;

    (void)snprintf(line, sizeof line, "scenario %s seed %llu linearization %s",
                   info->sc->path, (unsigned long long)info->seed,
                   stream_linearization_name(lin));
    st = stream_write_comment(fp, "filter input stream written by igi-sim "
                                  "(docs/filter_inputs.md)");
    if (st == STREAM_OK) {
        st = stream_write_comment(fp, line);
    }
    if (st == STREAM_OK) {
        st = stream_write_version(fp);
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (info->design_on[d]) {
            n_on++;
            dd = d;
        }
    }
    if (st == STREAM_OK && n_on == 1) {
        st = stream_write_design(fp, mis_design_letter(dd)[0], lin);
    }
    if (st == STREAM_OK) {
        st = stream_write_init(fp, info->t0_s, info->nav0);
    }
    return (st == STREAM_OK) ? MIS_OK : io_fail(st, err, errlen);
}

static int stream_sample(void *ctx, const mis_sample_rec *r, char *err, size_t errlen)
{
    stream_status st;
    if (r->ins == NULL) {
        return MIS_OK; /* the first sample: the init record */
    }
    st = stream_write_ins(((stream_out *)ctx)->fp, r->s->t_s, r->ins);
    return (st == STREAM_OK) ? MIS_OK : io_fail(st, err, errlen);
}

/* Before the update: the time update; after: the measurements processed,
 * as the filters received them (igi_real), then the baro measurement when a
 * design of the run takes it (D). */
static int stream_cycle(void *ctx, const mis_cycle_rec *r, char *err, size_t errlen)
{
    FILE *fp = ((stream_out *)ctx)->fp;
    stream_status st = STREAM_OK;
    size_t j;
    int a;
    if (!r->after) {
        st = stream_write_tu(fp, r->s->t_s);
        return (st == STREAM_OK) ? MIS_OK : io_fail(st, err, errlen);
    }
    for (j = 0; j < r->n_meas && st == STREAM_OK; ++j) {
        const sim_meas *mz = &r->meas[j];
        stream_meas m;
        m.is_prr = (mz->type == MEAS_PR) ? 0 : 1;
        st = stream_time_to_us(r->s->t_s, &m.t_us);
        if (st != STREAM_OK) {
            break;
        }
        m.sat_id = mz->sat_id;
        for (a = 0; a < 3; ++a) {
            m.sat_ecef_ft[a] = R(mz->sat_pos_ft[a]);
            m.sat_vel_ecef_fps[a] = m.is_prr ? R(mz->sat_vel_fps[a]) : (igi_real)0;
        }
        m.z = R(mz->value);
        st = stream_write_meas(fp, r->s->t_s, &m);
    }
    if (st == STREAM_OK && r->has_baro) {
        /* after the GPS ones, jammed or not: only when a design takes it */
        stream_baro b;
        st = stream_time_to_us(r->s->t_s, &b.t_us);
        if (st == STREAM_OK) {
            b.z_ft = R(r->baro_z_ft);
            st = stream_write_baro(fp, r->s->t_s, &b);
        }
    }
    return (st == STREAM_OK) ? MIS_OK : io_fail(st, err, errlen);
}

void stream_out_consumer(stream_out *s, FILE *fp, mis_consumer *c)
{
    s->fp = fp;
    *c = (mis_consumer){.ctx = s, .begin = stream_begin,
                        .sample = stream_sample, .cycle = stream_cycle};
}
