/*
 * filter_input.c -- filter input stream in memory, from a file or synthetic
 * (filter_input.h).
 */
#include "filter_input.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geodesy.h"
#include "igi_stream/convert.h"
#include "igi_stream/reader.h"
#include "rng.h"
#include "sim_types.h"

/* ---- growable arrays ------------------------------------------------------ */

static int grow(void **p, size_t *cap, size_t need, size_t elem)
{
    size_t c = *cap;
    void *q;
    if (need <= c) {
        return 0;
    }
    c = (c == 0u) ? 256u : c;
    while (c < need) {
        c *= 2u;
    }
    q = realloc(*p, c * elem);
    if (q == NULL) {
        return -1;
    }
    *p = q;
    *cap = c;
    return 0;
}

typedef struct fi_builder {
    fi_mission *m;
    size_t cap_ins, cap_meas, cap_cyc;
    size_t cyc_ins_first, cyc_dt_count;
    double cyc_dt_s;
    int in_cycle;                  /* a tu has been seen (measurements attach) */
} fi_builder;

static int add_ins(fi_builder *b, const igi_ins_sample *s)
{
    fi_mission *m = b->m;
    if (grow((void **)&m->ins, &b->cap_ins, m->n_ins + 1u, sizeof *m->ins) != 0) {
        return -1;
    }
    m->ins[m->n_ins++] = *s;
    b->cyc_dt_s += (double)s->dt_s;
    return 0;
}

static int add_tu(fi_builder *b, double t_s)
{
    fi_mission *m = b->m;
    fi_cycle *c;
    if (grow((void **)&m->cyc, &b->cap_cyc, m->n_cyc + 1u, sizeof *m->cyc) != 0) {
        return -1;
    }
    c = &m->cyc[m->n_cyc++];
    c->ins_first = b->cyc_ins_first;
    c->n_ins = m->n_ins - b->cyc_ins_first;
    c->meas_first = m->n_meas;
    c->n_meas = 0u;
    c->t_s = t_s;
    c->dt_s = b->cyc_dt_s;
    b->cyc_ins_first = m->n_ins;
    b->cyc_dt_s = 0.0;
    b->in_cycle = 1;
    return 0;
}

static int add_meas(fi_builder *b, const fi_meas *z)
{
    fi_mission *m = b->m;
    if (!b->in_cycle || m->n_ins != b->cyc_ins_first) {
        m->dropped++;              /* before the first tu, or INS steps pending */
        return 0;
    }
    if (grow((void **)&m->meas, &b->cap_meas, m->n_meas + 1u, sizeof *m->meas) != 0) {
        return -1;
    }
    m->meas[m->n_meas++] = *z;
    m->cyc[m->n_cyc - 1u].n_meas++;
    return 0;
}

static void finish(fi_builder *b)
{
    fi_mission *m = b->m;
    m->dropped += m->n_ins - b->cyc_ins_first;   /* INS steps after the last tu */
    m->n_ins = b->cyc_ins_first;
}

static void to_real3(const double *in, igi_real *out)
{
    out[0] = (igi_real)in[0];
    out[1] = (igi_real)in[1];
    out[2] = (igi_real)in[2];
}

/* ---- stream file ----------------------------------------------------------- */

/* The comment lines at the head of the file (the producer's provenance). */
static void read_note(const char *path, char *note, size_t len)
{
    char line[STREAM_MAX_LINE + 2];
    size_t used = 0u;
    FILE *fp = fopen(path, "r");
    note[0] = '\0';
    if (fp == NULL) {
        return;
    }
    while (fgets(line, (int)sizeof line, fp) != NULL && line[0] == '#') {
        const char *t = line + 1;
        size_t k;
        int w;
        while (*t == ' ') {
            ++t;
        }
        k = strcspn(t, "\r\n");
        w = snprintf(note + used, len - used, "%s%.*s", used > 0u ? "; " : "", (int)k, t);
        if (w < 0 || (size_t)w >= len - used) {
            break;
        }
        used += (size_t)w;
    }
    (void)fclose(fp);
}

int fi_load_stream(const char *path, fi_mission *m, char *msg, size_t msg_len)
{
    stream_reader rd;
    stream_record rec;
    fi_builder b;
    int res = STREAM_END, seen_init = 0, oom = 0;

    memset(m, 0, sizeof *m);
    memset(&b, 0, sizeof b);
    b.m = m;
    (void)snprintf(m->source, sizeof m->source, "%s", path);
    read_note(path, m->note, sizeof m->note);
    if (stream_reader_open_file(&rd, path) != 0) {
        (void)snprintf(msg, msg_len, "%s", rd.msg);
        return -1;
    }
    while (!oom && (res = stream_reader_next(&rd, &rec)) == STREAM_RECORD) {
        if (rec.kind == STREAM_REC_DESIGN) {
            m->have_hint = 1;
            m->hint_design = rec.design;
            m->hint_lin = rec.linearization;
        } else if (rec.kind == STREAM_REC_INIT) {
            (void)stream_record_to_nav_state(&rec, &m->nav0);
            seen_init = 1;
        } else if (rec.kind == STREAM_REC_INS) {
            igi_ins_sample s;
            (void)stream_record_to_ins_sample(&rec, &s);
            oom = add_ins(&b, &s) != 0;
        } else if (rec.kind == STREAM_REC_TU) {
            oom = add_tu(&b, rec.t_s) != 0;
        } else if (rec.kind == STREAM_REC_PR || rec.kind == STREAM_REC_PRR) {
            fi_meas z;
            (void)stream_record_to_meas(&rec, &z);
            oom = add_meas(&b, &z) != 0;
        }
    }
    stream_reader_close(&rd);
    if (oom) {
        (void)snprintf(msg, msg_len, "%s: out of memory", path);
        fi_free(m);
        return -1;
    }
    if (res == STREAM_ERROR) {
        (void)snprintf(msg, msg_len, "%s", rd.msg);
        fi_free(m);
        return -1;
    }
    if (!seen_init || m->n_cyc == 0u) {
        (void)snprintf(msg, msg_len, "%s: no init record or no complete cycle", path);
        fi_free(m);
        return -1;
    }
    finish(&b);
    return 0;
}

/* ---- synthetic mission ------------------------------------------------------- */

/* Range and range rate from (r, v) to the satellite (s, vs), all ECEF. */
static void range_rate(const double s[3], const double vs[3], const double r[3],
                       const double v[3], double *rho, double *rho_dot)
{
    double d[3], q = 0.0, rr = 0.0;
    int k;
    for (k = 0; k < 3; ++k) {
        d[k] = s[k] - r[k];
        q += d[k] * d[k];
    }
    q = sqrt(q);
    for (k = 0; k < 3; ++k) {
        rr += d[k] / q * (vs[k] - v[k]);
    }
    *rho = q;
    *rho_dot = rr;
}

/* The truth of the synthetic flight at time t. */
typedef struct fi_truth {
    double lat, lon, h, v[3], psi;
} fi_truth;

#define SYN_STEP_S     0.1
#define SYN_STEPS      50          /* per 5-s cycle */
#define SYN_SATS       4
#define SYN_SPEED_FPS  819.0
#define SYN_BANK_RAD   (30.0 * SIM_DEG)
#define SYN_SAT_RANGE_FT 6.6e7     /* ~20,100 km */
#define SYN_SAT_SPEED_FPS 1.0e4    /* ~3 km/s, ECEF */

/* Satellites of the synthetic mission: at fixed az/el from the start point
 * of tr, moving on straight lines; positions s0 at t = 0 and velocities vs. */
static void syn_satellites(const fi_truth *tr, double s0[SYN_SATS][3], double vs[SYN_SATS][3])
{
    /* satellites: azimuth (from north, cw) and elevation from the start [choice] */
    static const double sat_az[SYN_SATS] = { 30.0, 150.0, 250.0, 320.0 };
    static const double sat_el[SYN_SATS] = { 60.0, 35.0, 20.0, 45.0 };
    double r0[3], e[3], n[3], u[3];
    size_t k, j;
    geo_to_ecef(tr->lat, tr->lon, tr->h, r0);
    {
        const double sl = sin(tr->lat), cl = cos(tr->lat), so = sin(tr->lon), co = cos(tr->lon);
        e[0] = -so; e[1] = co; e[2] = 0.0;
        n[0] = -sl * co; n[1] = -sl * so; n[2] = cl;
        u[0] = cl * co; u[1] = cl * so; u[2] = sl;
    }
    for (j = 0u; j < SYN_SATS; ++j) {
        const double az = sat_az[j] * SIM_DEG, el = sat_el[j] * SIM_DEG;
        double rs = 0.0, dir[3], vn = 0.0;
        for (k = 0u; k < 3u; ++k) {
            const double los = cos(el) * sin(az) * e[k] + cos(el) * cos(az) * n[k]
                               + sin(el) * u[k];
            s0[j][k] = r0[k] + SYN_SAT_RANGE_FT * los;
            rs += s0[j][k] * s0[j][k];
        }
        rs = sqrt(rs);
        /* velocity perpendicular to the radius: (z x s) rotated by j*40 deg */
        dir[0] = -s0[j][1];
        dir[1] = s0[j][0];
        dir[2] = 0.0;
        {
            const double a = (double)j * 40.0 * SIM_DEG;
            double cr[3];
            cr[0] = (s0[j][1] * dir[2] - s0[j][2] * dir[1]) / rs;
            cr[1] = (s0[j][2] * dir[0] - s0[j][0] * dir[2]) / rs;
            cr[2] = (s0[j][0] * dir[1] - s0[j][1] * dir[0]) / rs;
            for (k = 0u; k < 3u; ++k) {
                dir[k] = cos(a) * dir[k] + sin(a) * cr[k];
                vn += dir[k] * dir[k];
            }
        }
        vn = sqrt(vn);
        for (k = 0u; k < 3u; ++k) {
            vs[j][k] = SYN_SAT_SPEED_FPS * dir[k] / vn;
        }
    }
}

/* One 0.1-s step of the coordinated turn (exact heading change, mid-point
 * position) of tr at heading rate omega; velocity change into dl, the wander
 * angle and the time advanced. */
static void syn_turn_step(fi_truth *tr, double omega, double *wander, double *t, double dl[3])
{
    double rm, rn;
    /* specific force = turn acceleration + g up */
    const double psi1 = tr->psi + omega * SYN_STEP_S;
    const double v1e = SYN_SPEED_FPS * sin(psi1), v1n = SYN_SPEED_FPS * cos(psi1);
    geo_radii(tr->lat, &rm, &rn);
    dl[0] = v1e - tr->v[0];
    dl[1] = v1n - tr->v[1];
    dl[2] = SIM_G_FPS2 * SYN_STEP_S;
    tr->lat += 0.5 * (tr->v[1] + v1n) * SYN_STEP_S / (rm + tr->h);
    tr->lon += 0.5 * (tr->v[0] + v1e) * SYN_STEP_S / ((rn + tr->h) * cos(tr->lat));
    tr->v[0] = v1e;
    tr->v[1] = v1n;
    tr->psi = psi1;
    *wander -= tr->v[0] * tan(tr->lat) / (rn + tr->h) * SYN_STEP_S;
    *t += SYN_STEP_S;
}

/* End of a cycle at time t: tu, then pr/prr per satellite, from the truth tr
 * and the INS-indicated position and velocity; 0 or -1. */
static int syn_cycle_meas(fi_builder *b, const fi_truth *tr, double ins_lat, double ins_lon,
                          double ins_h, const double ins_v[3], double s0[SYN_SATS][3],
                          double vs[SYN_SATS][3], double t, sim_rng *rng)
{
    static const int sat_id[SYN_SATS] = { 3, 11, 19, 27 };
    const double dtu0_ft = 1200.0, dtru_fps = 3.0;
    size_t k, j;
    double r_t[3], r_i[3], v_t[3], v_i[3];
    if (add_tu(b, t) != 0) {
        return -1;
    }
    geo_to_ecef(tr->lat, tr->lon, tr->h, r_t);
    geo_to_ecef(ins_lat, ins_lon, ins_h, r_i);
    geo_enu_to_ecef(tr->lat, tr->lon, tr->v, v_t);
    geo_enu_to_ecef(ins_lat, ins_lon, ins_v, v_i);
    for (j = 0u; j < SYN_SATS; ++j) {
        double sp[3], rho_t, rd_t, rho_i, rd_i;
        fi_meas z;
        for (k = 0u; k < 3u; ++k) {
            sp[k] = s0[j][k] + vs[j][k] * t;
        }
        range_rate(sp, vs[j], r_t, v_t, &rho_t, &rd_t);
        range_rate(sp, vs[j], r_i, v_i, &rho_i, &rd_i);
        memset(&z, 0, sizeof z);
        z.sat_id = sat_id[j];
        z.t_us = (int64_t)(t * 1.0e6 + 0.5);   /* the step's tag (t >= 0) */
        to_real3(sp, z.sat_ecef_ft);
        to_real3(vs[j], z.sat_vel_ecef_fps);
        z.is_prr = 0;
        z.z = (igi_real)((rho_t + dtu0_ft + dtru_fps * t + 20.0 * rng_gauss(rng))
                         - rho_i);
        if (add_meas(b, &z) != 0) {
            return -1;
        }
        z.is_prr = 1;
        z.z = (igi_real)((rd_t + dtru_fps + 0.45 * rng_gauss(rng)) - rd_i);
        if (add_meas(b, &z) != 0) {
            return -1;
        }
    }
    return 0;
}

int fi_synthetic(fi_mission *m, size_t n_cycles)
{
    /* INS errors, INS minus true [choice, magnitudes of Table 3-1's sigmas] */
    const double dr0_enu[3] = { 800.0, -600.0, 150.0 };   /* ft   */
    const double dv_enu[3] = { 0.4, -0.3, 0.0 };          /* ft/s */
    const double omega = SIM_G_FPS2 * tan(SYN_BANK_RAD) / SYN_SPEED_FPS; /* heading rate */
    double s0[SYN_SATS][3], vs[SYN_SATS][3];
    fi_builder b;
    fi_truth tr;
    sim_rng rng;
    double t = 0.0, wander = 0.05;
    size_t c, k;

    memset(m, 0, sizeof *m);
    memset(&b, 0, sizeof b);
    b.m = m;
    (void)snprintf(m->source, sizeof m->source, "synthetic");
    (void)snprintf(m->note, sizeof m->note, "bench/filter synthetic mission: 30-deg-bank "
                   "turn at 42.5 N, 23335 ft, 819 ft/s, 4 satellites, %lu cycles",
                   (unsigned long)n_cycles);
    if (n_cycles < 1u) {
        return -1;
    }
    rng_seed(&rng, 20240611u);   /* measurement noise: the simulator's generator */
    tr.lat = 42.5 * SIM_DEG;
    tr.lon = -71.0 * SIM_DEG;
    tr.h = 23335.0;
    tr.psi = 90.0 * SIM_DEG;                    /* heading east */
    tr.v[0] = SYN_SPEED_FPS * sin(tr.psi);
    tr.v[1] = SYN_SPEED_FPS * cos(tr.psi);
    tr.v[2] = 0.0;

    syn_satellites(&tr, s0, vs);

    m->nav0.t_us = 0;
    for (c = 0u; c <= n_cycles; ++c) {
        /* the INS-indicated state at the start (c == 0) and after each step */
        size_t steps = (c == 0u) ? 1u : (size_t)SYN_STEPS;
        size_t st;
        for (st = 0u; st < steps; ++st) {
            double rm, rn, dl[3], ins_lat, ins_lon, ins_h, ins_v[3];
            igi_ins_sample s;
            if (c > 0u) {
                syn_turn_step(&tr, omega, &wander, &t, dl);
            } else {
                dl[0] = dl[1] = dl[2] = 0.0;
            }
            geo_radii(tr.lat, &rm, &rn);
            ins_lat = tr.lat + (dr0_enu[1] + dv_enu[1] * t) / (rm + tr.h);
            ins_lon = tr.lon + (dr0_enu[0] + dv_enu[0] * t) / ((rn + tr.h) * cos(tr.lat));
            ins_h = tr.h + dr0_enu[2] + dv_enu[2] * t;
            for (k = 0u; k < 3u; ++k) {
                ins_v[k] = tr.v[k] + dv_enu[k];
            }
            if (c == 0u) {
                m->nav0.lat_rad = (igi_real)ins_lat;
                m->nav0.lon_rad = (igi_real)ins_lon;
                m->nav0.alt_ft = (igi_real)ins_h;
                for (k = 0u; k < 3u; ++k) {
                    m->nav0.v_enu_fps[k] = (igi_real)ins_v[k];
                }
                m->nav0.wander_rad = (igi_real)wander;
                continue;
            }
            s.t_us = (int64_t)(t * 1.0e6 + 0.5);
            s.dt_s = (igi_real)SYN_STEP_S;
            s.lat_rad = (igi_real)ins_lat;
            s.lon_rad = (igi_real)ins_lon;
            s.alt_ft = (igi_real)ins_h;
            for (k = 0u; k < 3u; ++k) {
                s.v_enu_fps[k] = (igi_real)ins_v[k];
                s.dv_enu_fps[k] = (igi_real)dl[k];
            }
            s.wander_rad = (igi_real)wander;
            if (add_ins(&b, &s) != 0) {
                fi_free(m);
                return -1;
            }
            if (st + 1u == steps) {
                if (syn_cycle_meas(&b, &tr, ins_lat, ins_lon, ins_h, ins_v,
                                   s0, vs, t, &rng) != 0) {
                    fi_free(m);
                    return -1;
                }
            }
        }
    }
    finish(&b);
    return 0;
}

void fi_free(fi_mission *m)
{
    free(m->ins);
    free(m->meas);
    free(m->cyc);
    m->ins = NULL;
    m->meas = NULL;
    m->cyc = NULL;
    m->n_ins = m->n_meas = m->n_cyc = 0u;
}
