/*
 * rp_design.h -- one filter of the replay harness (a design with one
 * linearization): its filter, its open cycle's record (replay_format.h), the
 * instruction counts and stack depths of its calls, and the operations on it:
 *   rp_call.c    the filter API calls, measured by the platform;
 *   rp_cycle.c   stream records in, cycle records out;
 *   rp_report.c  the output header and the target_<tag>.txt summary.
 */
#ifndef IGI_RP_DESIGN_H
#define IGI_RP_DESIGN_H

#include <stdint.h>

#include "igi/filter.h"
#include "igi_stream/convert.h"
#include "replay_format.h"
#include "rp_out.h"

#define RP_TAG_BYTES 24

/* API calls whose stack depth and instructions are tracked. */
enum rp_api {
    RP_API_INIT = 0,
    RP_API_INS,
    RP_API_TU,
    RP_API_PR,
    RP_API_PRR,
    RP_API_ESTIMATE,
    RP_API_BARO,
    RP_API_COUNT
};

typedef struct rp_design {
    igi_design design;
    char letter;
    char tag[RP_TAG_BYTES];     /* "<design>-<linearization>", in file names */
    size_t n;
    igi_filter filter;
    igi_filter_config cfg;
    igi_filter_estimate est;
    rp_out out;
    rp_out counts;
    int initialized;
    /* the open cycle */
    int cycle_open;
    uint32_t cycle_no;
    int32_t status_tu, status_other;
    uint32_t n_ins_cycle, n_meas;
    uint32_t accepted_bits, prr_bits, baro_bits;
    igi_real values[RP_OUT_REALS];
    /* instructions */
    uint32_t ins_insns_sum, ins_insns_max, tu_insns, est_insns;
    uint32_t meas_insns[RP_MAX_MEAS];
    uint32_t baro_insns;          /* the cycle's baro measurement (0: none) */
    /* stack (max over the mission) and error counts */
    uint32_t stack_max[RP_API_COUNT];
    int stack_overflow[RP_API_COUNT];
    uint32_t insns_max[RP_API_COUNT];
    uint32_t n_errors;
} rp_design;

/* The arguments of one measured call (the fields its API function uses). */
typedef struct rp_call {
    igi_filter *f;
    const igi_filter_config *cfg;
    const igi_nav_state *nav;
    const igi_ins_sample *ins;
    int64_t t_us;                  /* measurement time tag */
    const igi_real *sat;
    const igi_real *sat_vel;
    igi_real z;
    igi_meas_result *res;
    igi_filter_estimate *est;
} rp_call;

/* rp_call.c: the API function's name; call it through the platform's
 * measurement, keep d's maxima and error count; returns its status and the
 * instructions (0 when unavailable) in *insns. */
extern const char *const rp_api_name[RP_API_COUNT];
int32_t rp_call_api(rp_design *d, enum rp_api api, rp_call *c, uint32_t *insns);

/* rp_cycle.c: the records of the stream, in order.  A tu opens a cycle,
 * the next ins or tu (or rp_close_cycle at the end) writes its record. */
void rp_on_init(rp_design *d, const igi_nav_state *nav0);
void rp_on_ins(rp_design *d, const igi_ins_sample *s);
void rp_on_tu(rp_design *d, igi_real t_s);
void rp_on_meas(rp_design *d, const stream_meas *m);
/* A baro record: igi_filter_baro_altitude for design D, ignored by the
 * others (the report's designs fly on GPS alone, as in igi-sim). */
void rp_on_baro(rp_design *d, const stream_baro *b);
void rp_close_cycle(rp_design *d);

/* rp_report.c */
void rp_write_out_header(rp_design *d);
void rp_write_summary(rp_design *d, const char *dir, const char *method,
                      uint32_t n_records);

#endif /* IGI_RP_DESIGN_H */
