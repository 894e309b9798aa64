/*
 * test_filter_golden.c -- the firmware filter (U-D, Thornton/Bierman, scaled
 * states; firmware/include/igi/filter.h) replayed on three filter input
 * streams, against the independent numpy reference (conventional covariance
 * form, Joseph updates, float64; tools/igi/reference/filter_ref.py) for designs
 * A, B, C, D and both measurement linearizations.  Golden files, written by
 * tools/igi/reference/gen_filter_golden.py (format in its docstring):
 *   tests/golden/filter_<A|B|C>_<lin>.txt from the synthetic stream
 *     tests/golden/filter_stream_synth.txt (40 cycles, full detail, below);
 *   tests/golden/filter_D_<lin>.txt and filter_A_floor_baro_<lin>.txt from
 *     design D's synthetic stream tests/golden/filter_stream_synth_d.txt
 *     (the same flight, then a turn and a climb in jamming, wander angle
 *     0.6 rad, a baro record after every cycle's GPS measurements, jamming
 *     included): design D, and design A with the tilt floor 4.65e-12
 *     rad^2/s and the baro measurement (igi_filter_baro_altitude), 40
 *     cycles, full detail; the baro measurements' z_hat, residual,
 *     innovation variance and gradient (igi_filter_predict_baro, at the
 *     gradient cycles and one in jamming) compared as the GPS ones.  The
 *     baro records are taken out of the text here (load_stream_text) and
 *     applied after the cycle's GPS measurements, the stream's order.
 *     Tolerances TOL_D_*: as the A, B, C ones (measured: double |dx|/sigma
 *     3.0e-12, |dsigma|/sigma 6.5e-13, Q 7.2e-16, z_hat 4.7e-12; float
 *     1.2e-3, 1.7e-5, z_hat 3.1e-4, innovation variance 1.0e-6) except Q
 *     in float: D's ab Q holds (sigma_mis_h |dfh|)^2 with dfh the difference
 *     of two cycle-mean specific forces of ~g, which float forms with an
 *     error df ~2e-5 ft/s^2 (50 summed steps); relative to the whole ab Q,
 *     whose floor is n_abh dt = 1.4e-10, that is at most
 *     sigma_mis_h df / sqrt(n_abh dt) ~ 1.5e-3 (measured 9.3e-5 at a cycle
 *     whose |dfh| is 8e-3 ft/s^2): 2e-3.  (Double: the same bound with
 *     df ~ 4e-15, 3e-13, under 1e-12.)  The file's "# options:" settings
 *     must be the firmware's defaults to 4 eps;
 *   tests/golden/filter_mission_D_<lin>.txt: D on the mission stream with
 *     the baro records of tests/golden/filter_stream_mission_baro.txt (the
 *     `--design D` dump's, placed after the measurements of the cycle of
 *     their time: load_baro_file), every cycle's states and sigmas as the
 *     other mission files, tolerances TOL_MISSION_* (measured: double
 *     |dx|/sigma 4.7e-12, |dsigma|/sigma 2.7e-12; float 1.9e-3, 2.7e-5);
 *   tests/golden/filter_mission_<D>_<lin>.txt from the F-4 mission stream
 *     tests/golden/filter_stream_mission.txt (`igi-sim --dump-inputs`, the
 *     default scenario, 0-690 s: cruise, the figure eight and descent to
 *     10,000 ft, the 60/70-deg-bank zig-zags, the 5-g pull-up and climb, the
 *     start of jamming at 685 s): every one of the 138 cycles, states and
 *     sigmas before and after the update (the 1088 measurements are
 *     processed, not compared one by one: the synthetic files do that).
 *     Both linearizations fit in the size budget (1.8 MB stream + 6 x
 *     0.2 MB).  Tolerances (TOL_MISSION_*): double, the general 1e-9
 *     (measured |dx|/sigma <= 4.0e-12, |dsigma|/sigma <= 2.1e-12 over the 6
 *     runs, as on the synthetic stream: the maneuvers do not worsen the
 *     conditioning); float 5e-3 and 2e-4 (measured <= 1.8e-3 and 4.6e-5: the
 *     float input rounding below, over 3.5x more cycles; ~3x margin).
 *
 * Compared, for the first GOLDEN_CYCLES 5-s cycles (the stream's 40: level
 * flight, a 45-deg-bank turn, a descent, then 8 cycles of jamming):
 *   - each state estimate and 1-sigma after the time update and after the
 *     cycle's 8 scalar updates, as |C - numpy| / sigma_numpy of that state;
 *   - the diagonal process noise of every cycle (CIRIS Eqs. 3-1, 3-2, 3-7,
 *     clock, gyro, altimeter Eqs. 3-11, 3-13, 3-16, 3-27), relatively;
 *   - each scalar measurement's predicted value z_hat and residual in units
 *     of sqrt(innovation variance), and the innovation variance relatively;
 *   - the measurement gradients (some cycles), element i scaled by sigma_i
 *     and divided by sqrt(innovation variance): the change of z_hat that a
 *     gradient error makes for a 1-sigma state error, in innovation sigmas.
 *
 * Tolerances (why): the two sides are different algorithms on the same
 * model -- U-D factors in scaled units against a full P, Thornton against
 * Phi P Phi^T + Q, Bierman against Joseph -- so they agree to rounding error
 * amplified by the conditioning of the problem, not bit for bit.
 *   double: rounding is eps = 2.2e-16 per operation; the update of a state
 *     whose sigma falls by 1e2..1e3 (position 6000 ft -> 7 ft, clock phase
 *     1000 ft -> 10 ft), over 320 scalar updates and 2000 INS steps, loses a
 *     few decades: measured |dx|/sigma ~2e-12.  Tolerance 1e-9 sigma for
 *     estimates, sigmas, z_hat and residual (in innovation sigmas) and the
 *     innovation variance (relative); closed-form quantities (Q, gradients)
 *     1e-12, which is ~1e4 eps.  best_estimate the same (TOL_BEST_* below).
 *   float: eps = 1.2e-7, and the inputs themselves are rounded to float
 *     before the filter sees them: latitude and longitude to ~6e-8 rad
 *     (~1 ft on the ground), satellite ECEF coordinates (~8e7 ft) to ~4 ft,
 *     the altitude (~2.4e4 ft) to ~2e-3 ft, so that the line of sight
 *     carries ~1e-7 relative errors applied to ~7000-ft INS position errors,
 *     and the altitude change of a level cycle (Eq. 3-16, 3-27) carries
 *     ~1e-4 relative error.  Measured: |dx|/sigma ~1e-3, |dsigma|/sigma
 *     ~1.5e-5, Q ~3e-5, z_hat ~3e-4, innovation variance ~3e-6, gradient
 *     ~7e-7.  Tolerances, about 5x above: 5e-3, 1e-4, 2e-4, 2e-3, 2e-5, 5e-6.
 * The measured figures are printed by every test (the report quotes them).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "igi/filter.h"
#include "igi_stream/convert.h"
#include "igi_stream/reader.h"
#include "unity.h"

#define STREAM_PATH IGI_SOURCE_DIR "/tests/golden/filter_stream_synth.txt"
#define STREAM_D_PATH IGI_SOURCE_DIR "/tests/golden/filter_stream_synth_d.txt"
#define MISSION_STREAM_PATH IGI_SOURCE_DIR "/tests/golden/filter_stream_mission.txt"
#define MISSION_BARO_PATH IGI_SOURCE_DIR "/tests/golden/filter_stream_mission_baro.txt"
#define GOLDEN_DIR IGI_SOURCE_DIR "/tests/golden/"
#define GOLDEN_CYCLES 40
#define MISSION_CYCLES 138        /* 5 .. 690 s: through the start of jamming (685 s) */
#define MAX_CYCLES 160
#define MISSION_MEAS (136 * 8)    /* 4 pr + 4 prr per cycle, 5 .. 680 s */
#define MAX_MEAS 16
#define NMAX IGI_FILTER_MAX_STATES
#define LINE_LEN 4096
#define STREAM_TEXT_MAX (1L << 21) /* the synthetic streams are 0.5 MB, the mission 1.8 MB */
#define N_OPTIONS 12

#if IGI_REAL_IS_FLOAT
#define TOL_STATE_SIGMA 5e-3   /* |dx|/sigma */
#define TOL_SIGMA_REL 1e-4     /* |dsigma|/sigma */
#define TOL_Q_REL 2e-4
#define TOL_MEAS_SIGMA 2e-3    /* z_hat, residual: in sqrt(innovation variance) */
#define TOL_S_REL 2e-5         /* innovation variance, relative */
#define TOL_GRAD 5e-6
#define TOL_BEST_STATE_SIGMA TOL_STATE_SIGMA
#define TOL_BEST_MEAS_SIGMA TOL_MEAS_SIGMA
#define TOL_MISSION_STATE_SIGMA 5e-3  /* measured 1.8e-3 */
#define TOL_MISSION_SIGMA_REL 2e-4    /* measured 4.6e-5 */
#define TOL_D_STATE_SIGMA 5e-3
#define TOL_D_SIGMA_REL 1e-4
#define TOL_D_Q_REL 2e-3       /* measured 9.3e-5: the ab Q's cancellation, above */
#define TOL_D_MEAS_SIGMA 2e-3
#define TOL_D_S_REL 2e-5
#define TOL_DEFAULT_REL 4.8e-7        /* 4 float eps */
#define PRECISION "float"
#else
#define TOL_STATE_SIGMA 1e-9
#define TOL_SIGMA_REL 1e-9
#define TOL_Q_REL 1e-12
#define TOL_MEAS_SIGMA 1e-9
#define TOL_S_REL 1e-9
#define TOL_GRAD 1e-12
/* best_estimate: the same as legacy.  Its range-rate prediction
 * rho_dot(best) - rho_dot(INS) is formed without differencing large numbers
 * (docs/filter.md) and is within 4e-15 ft/s of an 80-bit evaluation on the
 * same state (mission and synthetic streams; pseudo-range 1.6e-11 ft), the
 * numpy reference within 3e-12 ft/s: measured |dx|/sigma 3.8e-12, z_hat
 * 5.6e-12 innovation sigmas.  (A midpoint rule for the rotation of the local
 * axes was off by 5.9e-9 ft/s and needed 1e-7 here.) */
#define TOL_BEST_STATE_SIGMA TOL_STATE_SIGMA
#define TOL_BEST_MEAS_SIGMA TOL_MEAS_SIGMA
#define TOL_MISSION_STATE_SIGMA TOL_STATE_SIGMA  /* measured 4.0e-12 */
#define TOL_MISSION_SIGMA_REL TOL_SIGMA_REL      /* measured 2.1e-12 */
#define TOL_D_STATE_SIGMA 1e-9
#define TOL_D_SIGMA_REL 1e-9
#define TOL_D_Q_REL 1e-12
#define TOL_D_MEAS_SIGMA 1e-9
#define TOL_D_S_REL 1e-9
#define TOL_DEFAULT_REL 8.9e-16       /* 4 double eps */
#define PRECISION "double"
#endif

typedef struct golden_meas {
    int is_prr;
    int is_baro;               /* kind "baro" (sat 0): igi_filter_baro_altitude */
    int sat;
    int has_grad;
    double z_hat, residual, innov_var;
    double h[NMAX];
} golden_meas;

typedef struct golden_cycle {
    double t_s;
    double prior_x[NMAX], prior_s[NMAX], post_x[NMAX], post_s[NMAX], q[NMAX];
    int have_prior, have_post, have_q;
    int n_meas, n_grad, n_grad_baro;
    golden_meas meas[MAX_MEAS];
} golden_cycle;

typedef struct golden_file {
    char design;
    char lin[16];
    size_t n;
    int n_cycles;
    char names[NMAX][16];
    /* The "# options:" line (D stream's files): baro=0|1, then the values of
     * OPTION_NAMES; have_options 0 when the file has none (defaults, no baro). */
    int have_options, baro;
    double options[N_OPTIONS];
    golden_cycle cyc[MAX_CYCLES + 1]; /* 1-based */
} golden_file;

/* The settings of the "# options:" line, in the generator's order. */
static const char *const OPTION_NAMES[N_OPTIONS] = {
    "sigma_baro_ft",   "tilt_q_floor_rad2ps", "sigma0_abh_fps2", "n_abh_fps2sq_ps",
    "sigma_mis_v_rad", "sigma_mis_h_rad",     "sigma_gz_fps2",   "d_gz_ft",
    "sigma0_csp",      "sigma_ge_fps2",       "sigma_gn_fps2",   "d_gh_ft"};

/* The worst agreement seen in one replay. */
typedef struct agreement {
    double state, sigma, q, z_hat, residual, innov_var, grad;
    int state_cycle, sigma_cycle;
    size_t state_idx, sigma_idx, q_idx;
    int q_cycle;
    int cycles_compared, meas_compared, grads_compared, grads_baro_compared;
    char where[256];           /* first hard failure (status or count), or "" */
} agreement;

static golden_file gf;
/* The stream being replayed, with its baro records turned into comments and
 * kept per cycle (baro_*): the stream reader of igi_stream handles the
 * records of A, B, C's streams; the baro record is applied here, after the
 * cycle's GPS measurements, as the stream's order says. */
static char stream_text[STREAM_TEXT_MAX];
static double baro_t_s[MAX_CYCLES + 1], baro_z_ft[MAX_CYCLES + 1];
static int baro_have[MAX_CYCLES + 1];
static double tu_t_s[MAX_CYCLES + 1];    /* time of each cycle's time update */
static long n_tu;
static igi_filter filt;
static igi_filter_scratch filt_scratch;
static agreement ag;

void setUp(void)
{
    memset(&ag, 0, sizeof ag);
}
void tearDown(void) {}

/* ---- golden file ----------------------------------------------------- */

/* Next blank-separated token of *p (modified in place), or NULL. */
static char *next_token(char **p)
{
    char *s = *p, *tok;
    while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') {
        s++;
    }
    if (*s == '\0') {
        *p = s;
        return NULL;
    }
    tok = s;
    while (*s != '\0' && *s != ' ' && *s != '\t' && *s != '\r' && *s != '\n') {
        s++;
    }
    if (*s != '\0') {
        *s++ = '\0';
    }
    *p = s;
    return tok;
}

static int token_double(char **p, double *out)
{
    char *tok = next_token(p);
    char *end = NULL;
    if (tok == NULL) {
        return -1;
    }
    *out = strtod(tok, &end);
    return (end == tok || *end != '\0') ? -1 : 0;
}

static int token_int(char **p, int *out)
{
    double v;
    if (token_double(p, &v) != 0 || v < 0.0 || v > 1e6) {
        return -1;
    }
    *out = (int)v;
    return 0;
}

static int token_doubles(char **p, double *out, size_t count)
{
    size_t i;
    for (i = 0; i < count; i++) {
        if (token_double(p, &out[i]) != 0) {
            return -1;
        }
    }
    return 0;
}

/* Parse the "# options: baro=B name=value ..." line (after "# options:")
 * into gf; 0 on success. */
static int parse_options(char *p)
{
    char *tok = next_token(&p);
    char *end = NULL;
    size_t i;
    if (tok == NULL || strncmp(tok, "baro=", 5) != 0) {
        return -1;
    }
    gf.baro = (int)strtol(tok + 5, &end, 10);
    if (end == tok + 5 || *end != '\0') {
        return -1;
    }
    for (i = 0; i < N_OPTIONS; i++) {
        size_t len = strlen(OPTION_NAMES[i]);
        tok = next_token(&p);
        if (tok == NULL || strncmp(tok, OPTION_NAMES[i], len) != 0 || tok[len] != '=') {
            return -1;
        }
        gf.options[i] = strtod(tok + len + 1, &end);
        if (end == tok + len + 1 || *end != '\0') {
            return -1;
        }
    }
    gf.have_options = 1;
    return 0;
}

/* Load tests/golden/filter_<prefix><stem>_<lin>.txt (stem: the design
 * letter, or e.g. "A_floor_baro") into gf; message on failure. */
static void load_golden(const char *prefix, const char *stem, char design, const char *lin,
                        int want_cycles)
{
    char path[512], line[LINE_LEN], msg[640];
    FILE *fp;
    long lineno = 0;
    memset(&gf, 0, sizeof gf);
    (void)snprintf(path, sizeof path, GOLDEN_DIR "filter_%s%s_%s.txt", prefix, stem, lin);
    fp = fopen(path, "r");
    if (fp == NULL) {
        (void)snprintf(msg, sizeof msg, "cannot open %s", path);
        TEST_FAIL_MESSAGE(msg);
    }
    while (fgets(line, sizeof line, fp) != NULL) {
        char *p = line;
        char *key;
        int cyc = 0, bad = 0;
        golden_cycle *gc = NULL;
        lineno++;
        if (strchr(line, '\n') == NULL && !feof(fp)) {
            bad = 1;                                     /* line too long */
        }
        if (!bad && strncmp(line, "# options:", 10) == 0) {
            p = line + 10;
            bad = parse_options(p) != 0;
            key = NULL;
        } else {
            key = bad ? NULL : next_token(&p);
        }
        if (key == NULL || key[0] == '#') {
            if (!bad) {
                continue;
            }
        } else if (strcmp(key, "golden") == 0) {
            /* golden 1 <design> <linearization> <n_states> <n_cycles> */
            char *ver = next_token(&p), *d = next_token(&p), *l = next_token(&p);
            int n = 0;
            bad = (ver == NULL || d == NULL || l == NULL || strcmp(ver, "1") != 0 ||
                   d[0] != design || strcmp(l, lin) != 0 || token_int(&p, &n) != 0 ||
                   token_int(&p, &gf.n_cycles) != 0 || n < 1 || n > NMAX ||
                   gf.n_cycles > MAX_CYCLES);
            if (!bad) {
                gf.n = (size_t)n;
            }
        } else if (strcmp(key, "states") == 0) {
            size_t i;
            for (i = 0; i < gf.n && !bad; i++) {
                char *nm = next_token(&p);
                if (nm == NULL) {
                    bad = 1;
                } else {
                    (void)snprintf(gf.names[i], sizeof gf.names[i], "%s", nm);
                }
            }
        } else if (strcmp(key, "units") == 0) {
            continue;
        } else if (token_int(&p, &cyc) != 0 || cyc < 1 || cyc > gf.n_cycles) {
            bad = 1;
        } else {
            gc = &gf.cyc[cyc];
            if (strcmp(key, "prior") == 0 || strcmp(key, "post") == 0) {
                int post = (key[1] == 'o');
                bad = token_double(&p, &gc->t_s) != 0 ||
                      token_doubles(&p, post ? gc->post_x : gc->prior_x, gf.n) != 0 ||
                      token_doubles(&p, post ? gc->post_s : gc->prior_s, gf.n) != 0;
                if (post) {
                    gc->have_post = 1;
                } else {
                    gc->have_prior = 1;
                }
            } else if (strcmp(key, "q") == 0) {
                bad = token_doubles(&p, gc->q, gf.n) != 0;
                gc->have_q = 1;
            } else if (strcmp(key, "grad") == 0 || strcmp(key, "meas") == 0) {
                char *kind = next_token(&p);
                int sat = 0;
                golden_meas *gm;
                int is_grad = (key[0] == 'g');
                int idx = gc->n_meas;      /* a grad line precedes its meas line */
                bad = (kind == NULL || token_int(&p, &sat) != 0 || idx >= MAX_MEAS);
                if (!bad) {
                    gm = &gc->meas[idx];
                    gm->is_prr = (strcmp(kind, "prr") == 0);
                    gm->is_baro = (strcmp(kind, "baro") == 0);
                    gm->sat = sat;
                    if (is_grad) {
                        gm->has_grad = 1;
                        if (gm->is_baro) {
                            gc->n_grad_baro++;
                        } else {
                            gc->n_grad++;
                        }
                        bad = token_doubles(&p, gm->h, gf.n) != 0;
                    } else {
                        bad = token_double(&p, &gm->z_hat) != 0 ||
                              token_double(&p, &gm->residual) != 0 ||
                              token_double(&p, &gm->innov_var) != 0;
                        gc->n_meas++;
                    }
                }
            } else {
                bad = 1;
            }
        }
        if (bad) {
            (void)fclose(fp);
            (void)snprintf(msg, sizeof msg, "%s:%ld: malformed golden line", path, lineno);
            TEST_FAIL_MESSAGE(msg);
        }
    }
    (void)fclose(fp);
    gf.design = design;
    (void)snprintf(gf.lin, sizeof gf.lin, "%s", lin);
    if (gf.n == 0 || gf.n_cycles < want_cycles) {
        (void)snprintf(msg, sizeof msg, "%s: no header or fewer than %d cycles", path,
                       want_cycles);
        TEST_FAIL_MESSAGE(msg);
    }
}

/* ---- comparison -------------------------------------------------------- */

static double dabs(double v) { return v < 0.0 ? -v : v; }

static void note_fail(const char *what, int cycle, int status)
{
    if (ag.where[0] == '\0') {
        (void)snprintf(ag.where, sizeof ag.where, "%s failed at cycle %d (status %d %s)",
                       what, cycle, status, igi_status_name((igi_status)status));
    }
}

static void compare_state(int cycle, const double *gx, const double *gs)
{
    igi_filter_estimate est;
    size_t i;
    igi_status st = igi_filter_get_estimate(&filt, &est);
    if (st != IGI_OK) {
        note_fail("igi_filter_get_estimate", cycle, (int)st);
        return;
    }
    if (est.n_states != gf.n) {
        note_fail("state count", cycle, -100);
        return;
    }
    for (i = 0; i < gf.n; i++) {
        double dx = dabs((double)est.x[i] - gx[i]) / gs[i];
        double ds = dabs((double)est.sigma[i] - gs[i]) / gs[i];
        if (!(dx <= ag.state)) {            /* NaN counts as the worst */
            ag.state = (dx == dx) ? dx : 1e300;
            ag.state_cycle = cycle;
            ag.state_idx = i;
        }
        if (!(ds <= ag.sigma)) {
            ag.sigma = (ds == ds) ? ds : 1e300;
            ag.sigma_cycle = cycle;
            ag.sigma_idx = i;
        }
    }
}

static void compare_q(int cycle)
{
    igi_filter_raw raw;
    size_t i;
    igi_status st = igi_filter_get_raw(&filt, &raw);
    if (st != IGI_OK) {
        note_fail("igi_filter_get_raw", cycle, (int)st);
        return;
    }
    for (i = 0; i < gf.n; i++) {
        double sc = (double)raw.scale[i];
        double q = (double)raw.q_last[i] / (sc * sc);     /* internal -> report units */
        double g = gf.cyc[cycle].q[i];
        double d = (g != 0.0) ? dabs(q - g) / dabs(g) : dabs(q);
        if (!(d <= ag.q)) {
            ag.q = (d == d) ? d : 1e300;
            ag.q_idx = i;
            ag.q_cycle = cycle;
        }
    }
}

static void worst(double *slot, double v)
{
    if (!(v <= *slot)) {
        *slot = (v == v) ? v : 1e300;
    }
}
/* Read a stream file into stream_text; turn each "baro <t_s> <z_ft>" line
 * into a comment and keep its values as the baro record of its cycle (the
 * count of "tu" lines before it).  Returns the text's length, or -1 with a
 * message in ag.where. */
static long load_stream_text(const char *path)
{
    FILE *fp = fopen(path, "rb");
    long len, cycle = 0;
    char *line;
    memset(baro_have, 0, sizeof baro_have);
    if (fp == NULL) {
        (void)snprintf(ag.where, sizeof ag.where, "cannot open %s", path);
        return -1;
    }
    len = (long)fread(stream_text, 1, sizeof stream_text - 1, fp);
    if (!feof(fp) || ferror(fp)) {
        (void)fclose(fp);
        (void)snprintf(ag.where, sizeof ag.where, "%s: larger than %ld bytes or unreadable",
                       path, (long)STREAM_TEXT_MAX - 1);
        return -1;
    }
    (void)fclose(fp);
    stream_text[len] = '\0';
    for (line = stream_text; line != NULL && *line != '\0';) {
        char *next = strchr(line, '\n');
        if (strncmp(line, "tu ", 3) == 0) {
            cycle++;
            if (cycle <= MAX_CYCLES) {
                tu_t_s[cycle] = strtod(line + 3, NULL);
            }
        } else if (strncmp(line, "baro ", 5) == 0) {
            char *end1 = NULL, *end2 = NULL;
            double t = strtod(line + 5, &end1);
            double z = strtod(end1, &end2);
            if (cycle < 1 || cycle > MAX_CYCLES || baro_have[cycle] || end1 == line + 5 ||
                end2 == end1) {
                (void)snprintf(ag.where, sizeof ag.where,
                               "%s: baro record outside a cycle, repeated or malformed "
                               "(cycle %ld)", path, cycle);
                return -1;
            }
            baro_t_s[cycle] = t;
            baro_z_ft[cycle] = z;
            baro_have[cycle] = 1;
            line[0] = '#';
        }
        line = (next != NULL) ? next + 1 : NULL;
    }
    n_tu = cycle;
    return len;
}

/* Read a file of baro records ("baro <t_s> <z_ft>" lines; others ignored)
 * into the cycles of the stream loaded last whose time update has that
 * time (gen_filter_golden.py's merge_baro).  0, or -1 with a message in
 * ag.where. */
static int load_baro_file(const char *path)
{
    char line[LINE_LEN];
    FILE *fp = fopen(path, "r");
    long lineno = 0;
    if (fp == NULL) {
        (void)snprintf(ag.where, sizeof ag.where, "cannot open %s", path);
        return -1;
    }
    while (fgets(line, sizeof line, fp) != NULL) {
        char *end1 = NULL, *end2 = NULL;
        double t, z;
        long c;
        lineno++;
        if (strncmp(line, "baro ", 5) != 0) {
            continue;
        }
        t = strtod(line + 5, &end1);
        z = strtod(end1, &end2);
        c = 1;
        while (c <= n_tu && c <= MAX_CYCLES && tu_t_s[c] != t) {
            c++;
        }
        if (end1 == line + 5 || end2 == end1 || c > n_tu || c > MAX_CYCLES || baro_have[c]) {
            (void)fclose(fp);
            (void)snprintf(ag.where, sizeof ag.where,
                           "%s:%ld: malformed, repeated or without a time update", path,
                           lineno);
            return -1;
        }
        baro_t_s[c] = t;
        baro_z_ft[c] = z;
        baro_have[c] = 1;
    }
    (void)fclose(fp);
    return 0;
}

/* Compare one processed measurement with its golden entry. */
static void compare_meas(const golden_meas *gm, const igi_meas_result *mr)
{
    double sq = sqrt(gm->innov_var);
    worst(&ag.z_hat, dabs((double)mr->predicted - gm->z_hat) / sq);
    worst(&ag.residual, dabs((double)mr->residual - gm->residual) / sq);
    worst(&ag.innov_var, dabs((double)mr->innov_var - gm->innov_var) / gm->innov_var);
    ag.meas_compared++;
}

/* The baro record of the cycle, if any, after the cycle's GPS measurements:
 * igi_filter_baro_altitude tagged with the record's time; compared with
 * the golden entry *meas_idx unless states_only. */
static void apply_baro(int cycle, int states_only, int *meas_idx)
{
    igi_meas_result mr;
    int64_t t_us = 0;
    igi_status st;
    if (cycle < 1 || !baro_have[cycle] || ag.where[0] != '\0') {
        return;
    }
    baro_have[cycle] = 0;                 /* once */
    if (stream_time_to_us(baro_t_s[cycle], &t_us) != STREAM_OK) {
        note_fail("baro record time", cycle, -104);
        return;
    }
    if (!states_only) {
        const golden_meas *gm = &gf.cyc[cycle].meas[*meas_idx < MAX_MEAS ? *meas_idx : 0];
        if (*meas_idx >= gf.cyc[cycle].n_meas || !gm->is_baro) {
            note_fail("baro measurement order against the golden file", cycle, -102);
            return;
        }
        if (gm->has_grad) {
            igi_real h[NMAX], z_hat;
            size_t i;
            st = igi_filter_predict_baro(&filt, h, &z_hat);
            if (st != IGI_OK) {
                note_fail("igi_filter_predict_baro", cycle, (int)st);
                return;
            }
            for (i = 0; i < gf.n; i++) {
                /* z change per 1-sigma state error, in innovation sigmas */
                worst(&ag.grad, dabs((double)h[i] - gm->h[i]) * gf.cyc[cycle].prior_s[i] /
                                    sqrt(gm->innov_var));
            }
            ag.grads_baro_compared++;
        }
    }
    st = igi_filter_baro_altitude(&filt, t_us, (igi_real)baro_z_ft[cycle], &mr);
    if (st != IGI_OK || !mr.accepted) {
        note_fail("igi_filter_baro_altitude", cycle, st != IGI_OK ? (int)st : -103);
        return;
    }
    if (states_only) {
        ag.meas_compared++;
        return;
    }
    compare_meas(&gf.cyc[cycle].meas[*meas_idx], &mr);
    (*meas_idx)++;
}

/* Replay a stream through the C filter for one design/linearization over
 * n_cycles cycles; states_only: the golden file has states and sigmas only
 * (mission), so Q and the measurements are processed but not compared.
 * The stream's baro records are processed when the golden file says baro=1
 * (design D's files, and A's with the tilt floor), and the tilt floor is
 * the file's option. */
static void replay(igi_design design, igi_linearization lin, const char *stream_path,
                   const char *baro_path, int n_cycles, int states_only)
{
    stream_reader rd;
    stream_record rec;
    igi_filter_config cfg;
    int cycle = 0, meas_idx = 0, res;
    long len;
    igi_status st;

    st = igi_filter_default_config(&cfg);

    cfg.design = design;
    TEST_ASSERT_EQUAL_INT_MESSAGE(IGI_OK, st, "igi_filter_default_config");
    cfg.linearization = lin;
    cfg.gate_sigma = IGI_R(0.0);          /* the reference has no gate */
    if (gf.have_options) {
        cfg.tilt_q_floor_rad2ps = (igi_real)gf.options[1];
    }

    len = load_stream_text(stream_path);
    TEST_ASSERT_TRUE_MESSAGE(len >= 0, ag.where);
    if (baro_path != NULL) {
        TEST_ASSERT_EQUAL_INT_MESSAGE(0, load_baro_file(baro_path), ag.where);
    }
    if (!gf.baro && design != IGI_DESIGN_D) {
        memset(baro_have, 0, sizeof baro_have);  /* A, B, C ignore the baro records */
    }
    stream_reader_open_mem(&rd, stream_text, (size_t)len, stream_path);
    while ((res = stream_reader_next(&rd, &rec)) == STREAM_RECORD && ag.where[0] == '\0') {
        if (rec.kind == STREAM_REC_INIT) {
            igi_nav_state nav0;
            (void)stream_record_to_nav_state(&rec, &nav0);
            st = igi_filter_init(&filt, &cfg, &nav0, &filt_scratch);
            if (st != IGI_OK) {
                note_fail("igi_filter_init", 0, (int)st);
            }
        } else if (rec.kind == STREAM_REC_INS) {
            igi_ins_sample s;
            apply_baro(cycle, states_only, &meas_idx);
            (void)stream_record_to_ins_sample(&rec, &s);
            st = igi_filter_ins_sample(&filt, &s);
            if (st != IGI_OK) {
                note_fail("igi_filter_ins_sample", cycle, (int)st);
            }
        } else if (rec.kind == STREAM_REC_TU) {
            if (cycle >= 1) {
                apply_baro(cycle, states_only, &meas_idx);
                if (!states_only && meas_idx != gf.cyc[cycle].n_meas) {
                    note_fail("measurement count of a cycle", cycle, -101);
                }
                compare_state(cycle, gf.cyc[cycle].post_x, gf.cyc[cycle].post_s);
                ag.cycles_compared++;
            }
            if (cycle >= n_cycles) {
                break;
            }
            st = igi_filter_time_update(&filt);
            if (st != IGI_OK) {
                note_fail("igi_filter_time_update", cycle + 1, (int)st);
                break;
            }
            cycle++;
            meas_idx = 0;
            compare_state(cycle, gf.cyc[cycle].prior_x, gf.cyc[cycle].prior_s);
            if (!states_only) {
                compare_q(cycle);
            }
        } else if ((rec.kind == STREAM_REC_PR || rec.kind == STREAM_REC_PRR) && cycle >= 1) {
            const golden_meas *gm = &gf.cyc[cycle].meas[meas_idx < MAX_MEAS ? meas_idx : 0];
            int is_prr = (rec.kind == STREAM_REC_PRR);
            stream_meas zm;
            igi_real h[NMAX], z_hat;
            igi_meas_result mr;
            double sq;
            (void)stream_record_to_meas(&rec, &zm);
            if (states_only) {
                st = stream_meas_apply(&filt, &zm, &mr);
                if (st != IGI_OK || !mr.accepted) {
                    note_fail(is_prr ? "igi_filter_range_rate" : "igi_filter_pseudorange",
                              cycle, st != IGI_OK ? (int)st : -103);
                    break;
                }
                ag.meas_compared++;
                continue;
            }
            if (meas_idx >= gf.cyc[cycle].n_meas || gm->is_baro || gm->is_prr != is_prr ||
                gm->sat != rec.sat_id) {
                note_fail("measurement order against the golden file", cycle, -102);
                break;
            }
            sq = sqrt(gm->innov_var);
            if (gm->has_grad) {
                size_t i;
                st = is_prr ? igi_filter_predict_prr(&filt, zm.sat_ecef_ft, zm.sat_vel_ecef_fps,
                                                     h, &z_hat)
                            : igi_filter_predict_pr(&filt, zm.sat_ecef_ft, h, &z_hat);
                if (st != IGI_OK) {
                    note_fail("igi_filter_predict_pr/prr", cycle, (int)st);
                    break;
                }
                for (i = 0; i < gf.n; i++) {
                    /* z change per 1-sigma state error, in innovation sigmas */
                    double sig = gf.cyc[cycle].prior_s[i];
                    worst(&ag.grad, dabs((double)h[i] - gm->h[i]) * sig / sq);
                }
                ag.grads_compared++;
            }
            st = stream_meas_apply(&filt, &zm, &mr);
            if (st != IGI_OK || !mr.accepted) {
                note_fail(is_prr ? "igi_filter_range_rate" : "igi_filter_pseudorange", cycle,
                          st != IGI_OK ? (int)st : -103);
                break;
            }
            compare_meas(gm, &mr);
            meas_idx++;
        }
    }
    if (res == STREAM_ERROR) {
        (void)snprintf(ag.where, sizeof ag.where, "stream: %s", rd.msg);
    }
    /* The stream may end right after the last compared cycle. */
    if (res == STREAM_END && cycle == n_cycles && ag.cycles_compared == n_cycles - 1) {
        apply_baro(cycle, states_only, &meas_idx);
        if (!states_only && meas_idx != gf.cyc[cycle].n_meas) {
            note_fail("measurement count of a cycle", cycle, -101);
        }
        compare_state(cycle, gf.cyc[cycle].post_x, gf.cyc[cycle].post_s);
        ag.cycles_compared++;
    }
    stream_reader_close(&rd);
}

/* Tolerances of one comparison (the TOL_* above, per golden set). */
typedef struct tolerances {
    double state, sigma, q, meas, s_rel, grad;
} tolerances;

static void check_golden(const char *stem, igi_design design, char dch, igi_linearization lin,
                         const char *lname, const char *stream_path, const tolerances *tol)
{
    char msg[512];
    int expect_meas = 0, expect_grads = 0, expect_grads_baro = 0, k;
    load_golden("", stem, dch, lname, GOLDEN_CYCLES);
    for (k = 1; k <= GOLDEN_CYCLES; k++) {
        expect_meas += gf.cyc[k].n_meas;
        expect_grads += gf.cyc[k].n_grad;
        expect_grads_baro += gf.cyc[k].n_grad_baro;
        TEST_ASSERT_TRUE_MESSAGE(gf.cyc[k].have_prior && gf.cyc[k].have_post &&
                                 gf.cyc[k].have_q, "golden cycle incomplete");
    }
    replay(design, lin, stream_path, NULL, GOLDEN_CYCLES, 0);
    (void)snprintf(msg, sizeof msg,
                   "%s %s %s: max |dx|/sigma %.3g (cycle %d %s), max |dsigma|/sigma %.3g "
                   "(cycle %d %s), Q rel %.3g (cycle %d %s), z_hat %.3g, residual %.3g, innov var rel "
                   "%.3g, gradient %.3g [%d cycles, %d meas, %d + %d baro gradients]",
                   stem, lname, PRECISION, ag.state, ag.state_cycle, gf.names[ag.state_idx],
                   ag.sigma, ag.sigma_cycle, gf.names[ag.sigma_idx], ag.q, ag.q_cycle,
                   gf.names[ag.q_idx], ag.z_hat,
                   ag.residual, ag.innov_var, ag.grad, ag.cycles_compared,
                   ag.meas_compared, ag.grads_compared, ag.grads_baro_compared);
    printf("%s\n", msg);
    TEST_ASSERT_EQUAL_STRING_MESSAGE("", ag.where, msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(GOLDEN_CYCLES, ag.cycles_compared, msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(expect_meas, ag.meas_compared, msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(expect_grads, ag.grads_compared, msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(expect_grads_baro, ag.grads_baro_compared, msg);
    TEST_ASSERT_TRUE_MESSAGE(expect_meas > 0 && expect_grads > 0, "golden file has no measurements");
    TEST_ASSERT_TRUE_MESSAGE(ag.state <= tol->state, msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.sigma <= tol->sigma, msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.q <= tol->q, msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.z_hat <= tol->meas, msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.residual <= tol->meas, msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.innov_var <= tol->s_rel, msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.grad <= tol->grad, msg);
}

static void check_design(igi_design design, char dch, igi_linearization lin, const char *lname)
{
    char stem[2];
    const tolerances tol = {
        lin == IGI_LIN_BEST_ESTIMATE ? TOL_BEST_STATE_SIGMA : TOL_STATE_SIGMA, TOL_SIGMA_REL,
        TOL_Q_REL, lin == IGI_LIN_BEST_ESTIMATE ? TOL_BEST_MEAS_SIGMA : TOL_MEAS_SIGMA,
        TOL_S_REL, TOL_GRAD};
    stem[0] = dch;
    stem[1] = '\0';
    check_golden(stem, design, dch, lin, lname, STREAM_PATH, &tol);
    TEST_ASSERT_FALSE_MESSAGE(gf.have_options, "A, B, C golden files have no options line");
}

/* The D stream's files (tests/golden/filter_D_*, filter_A_floor_baro_*): the
 * baro measurement every cycle, maneuvers and the wander angle of 0.6 rad;
 * tolerances TOL_D_* (header comment).  Their "# options:" line must give the
 * firmware's defaults of the baro and design-D settings (the tilt floor is
 * the file's setting), so that the comparison checks the model, and the
 * defaults agree with the reference's derivation from Table 2-5. */
static void check_d_stream(const char *stem, igi_design design, char dch,
                           igi_linearization lin, const char *lname)
{
    const tolerances tol = {TOL_D_STATE_SIGMA, TOL_D_SIGMA_REL, TOL_D_Q_REL,
                            TOL_D_MEAS_SIGMA,  TOL_D_S_REL,     TOL_GRAD};
    igi_filter_config def;
    char msg[256];
    double want[N_OPTIONS];
    size_t i;
    check_golden(stem, design, dch, lin, lname, STREAM_D_PATH, &tol);
    TEST_ASSERT_TRUE_MESSAGE(gf.have_options && gf.baro == 1, "D stream file: options, baro=1");
    TEST_ASSERT_TRUE_MESSAGE(ag.grads_baro_compared > 0, "D stream file: no baro gradients");
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&def));
    want[0] = (double)def.sigma_baro_ft;
    want[1] = gf.options[1];
    want[2] = (double)def.sigma0_abh_fps2;
    want[3] = (double)def.n_abh_fps2sq_ps;
    want[4] = (double)def.sigma_mis_v_rad;
    want[5] = (double)def.sigma_mis_h_rad;
    want[6] = (double)def.sigma_gz_fps2;
    want[7] = (double)def.d_gz_ft;
    want[8] = (double)def.sigma0_csp;
    want[9] = (double)def.sigma_ge_fps2;
    want[10] = (double)def.sigma_gn_fps2;
    want[11] = (double)def.d_gh_ft;
    for (i = 0; i < N_OPTIONS; i++) {
        /* the reference's value in the precision of the build: relative 4 eps */
        double d = dabs(want[i] - gf.options[i]) / dabs(gf.options[i] != 0.0 ? gf.options[i] : 1.0);
        (void)snprintf(msg, sizeof msg, "default %s: firmware %.17g, reference %.17g",
                       OPTION_NAMES[i], want[i], gf.options[i]);
        TEST_ASSERT_TRUE_MESSAGE(d <= TOL_DEFAULT_REL, msg);
    }
}

/* The F-4 mission stream: every cycle's states and sigmas, before and after
 * the measurement update (tolerances TOL_MISSION_*, header comment). */
static void check_mission(igi_design design, char dch, igi_linearization lin,
                          const char *lname)
{
    char msg[512];
    char stem[2];
    int k;
    stem[0] = dch;
    stem[1] = '\0';
    load_golden("mission_", stem, dch, lname, MISSION_CYCLES);
    for (k = 1; k <= MISSION_CYCLES; k++) {
        TEST_ASSERT_TRUE_MESSAGE(gf.cyc[k].have_prior && gf.cyc[k].have_post,
                                 "mission golden cycle incomplete");
    }
    replay(design, lin, MISSION_STREAM_PATH, design == IGI_DESIGN_D ? MISSION_BARO_PATH : NULL,
           MISSION_CYCLES, 1);
    (void)snprintf(msg, sizeof msg,
                   "mission %c %s %s: max |dx|/sigma %.3g (cycle %d %s), max |dsigma|/sigma "
                   "%.3g (cycle %d %s) [%d cycles, %d meas]",
                   dch, lname, PRECISION, ag.state, ag.state_cycle, gf.names[ag.state_idx],
                   ag.sigma, ag.sigma_cycle, gf.names[ag.sigma_idx], ag.cycles_compared,
                   ag.meas_compared);
    printf("%s\n", msg);
    TEST_ASSERT_EQUAL_STRING_MESSAGE("", ag.where, msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(MISSION_CYCLES, ag.cycles_compared, msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(MISSION_MEAS + (design == IGI_DESIGN_D ? MISSION_CYCLES : 0),
                                  ag.meas_compared, msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.state <= TOL_MISSION_STATE_SIGMA, msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.sigma <= TOL_MISSION_SIGMA_REL, msg);
}

static void test_mission_a_legacy_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_A, 'A', IGI_LIN_LEGACY, "legacy");
}
static void test_mission_a_best_estimate_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_A, 'A', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}
static void test_mission_b_legacy_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_B, 'B', IGI_LIN_LEGACY, "legacy");
}
static void test_mission_b_best_estimate_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_B, 'B', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}
static void test_mission_c_legacy_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_C, 'C', IGI_LIN_LEGACY, "legacy");
}
static void test_mission_c_best_estimate_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_C, 'C', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}

static void test_design_a_legacy_matches_numpy_reference(void)
{
    check_design(IGI_DESIGN_A, 'A', IGI_LIN_LEGACY, "legacy");
}
static void test_design_a_best_estimate_matches_numpy_reference(void)
{
    check_design(IGI_DESIGN_A, 'A', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}
static void test_design_b_legacy_matches_numpy_reference(void)
{
    check_design(IGI_DESIGN_B, 'B', IGI_LIN_LEGACY, "legacy");
}
static void test_design_b_best_estimate_matches_numpy_reference(void)
{
    check_design(IGI_DESIGN_B, 'B', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}
static void test_design_c_legacy_matches_numpy_reference(void)
{
    check_design(IGI_DESIGN_C, 'C', IGI_LIN_LEGACY, "legacy");
}
static void test_design_c_best_estimate_matches_numpy_reference(void)
{
    check_design(IGI_DESIGN_C, 'C', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}

static void test_mission_d_legacy_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_D, 'D', IGI_LIN_LEGACY, "legacy");
}
static void test_mission_d_best_estimate_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_D, 'D', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}

static void test_design_d_legacy_matches_numpy_reference(void)
{
    check_d_stream("D", IGI_DESIGN_D, 'D', IGI_LIN_LEGACY, "legacy");
}
static void test_design_d_best_estimate_matches_numpy_reference(void)
{
    check_d_stream("D", IGI_DESIGN_D, 'D', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}
static void test_design_a_tilt_floor_and_baro_legacy_match_numpy_reference(void)
{
    check_d_stream("A_floor_baro", IGI_DESIGN_A, 'A', IGI_LIN_LEGACY, "legacy");
}
static void test_design_a_tilt_floor_and_baro_best_estimate_match_numpy_reference(void)
{
    check_d_stream("A_floor_baro", IGI_DESIGN_A, 'A', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_design_a_legacy_matches_numpy_reference);
    RUN_TEST(test_design_a_best_estimate_matches_numpy_reference);
    RUN_TEST(test_design_b_legacy_matches_numpy_reference);
    RUN_TEST(test_design_b_best_estimate_matches_numpy_reference);
    RUN_TEST(test_design_c_legacy_matches_numpy_reference);
    RUN_TEST(test_design_c_best_estimate_matches_numpy_reference);
    RUN_TEST(test_design_d_legacy_matches_numpy_reference);
    RUN_TEST(test_design_d_best_estimate_matches_numpy_reference);
    RUN_TEST(test_design_a_tilt_floor_and_baro_legacy_match_numpy_reference);
    RUN_TEST(test_design_a_tilt_floor_and_baro_best_estimate_match_numpy_reference);
    RUN_TEST(test_mission_a_legacy_matches_numpy_reference);
    RUN_TEST(test_mission_a_best_estimate_matches_numpy_reference);
    RUN_TEST(test_mission_b_legacy_matches_numpy_reference);
    RUN_TEST(test_mission_b_best_estimate_matches_numpy_reference);
    RUN_TEST(test_mission_c_legacy_matches_numpy_reference);
    RUN_TEST(test_mission_c_best_estimate_matches_numpy_reference);
    RUN_TEST(test_mission_d_legacy_matches_numpy_reference);
    RUN_TEST(test_mission_d_best_estimate_matches_numpy_reference);
    return UNITY_END();
}
