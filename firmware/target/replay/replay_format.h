/*
 * replay_format.h -- the output files of the replay harness (host and target
 * alike; both little-endian, IEEE-754).
 *
 * The input is the packed filter input stream of the stream library
 * (igi_stream/pack.h), written by igi-stream-pack on the host.
 *
 * Replay output, one file per design (out_<D>.bin), RP_FORMAT_VERSION:
 *      header  RP_OUT_HEADER_BYTES:
 *        0  char[8]  "IGIRPO1\0"
 *        8  u32      RP_FORMAT_VERSION
 *       12  u32      sizeof(igi_real) (4 or 8)
 *       16  u32      design (1 A, 2 B, 3 C, 4 D)
 *       20  u32      n_states
 *       24  u32      linearization (1 legacy, 2 best_estimate)
 *       28  u32      record bytes
 *       32  u32      sizeof(igi_filter)
 *       36  u32      sizeof(igi_ud_work)
 *       40  u32      sizeof(igi_filter_config)
 *       44  u32      sizeof(igi_filter_estimate)
 *       48  char[16] platform ("x86_64", "cortex-m4f", ...)
 *       64  char[20][16] state names (igi_filter_state_name), NUL padded
 *      records, one per filter cycle (a `tu` and the measurements after it),
 *      RP_OUT_RECORD_BYTES(sizeof(igi_real)):
 *        0  u32      cycle number (1 = first tu)
 *        4  i32      status of igi_filter_time_update
 *        8  i32      first non-OK status of the cycle's other calls (0 none)
 *       12  u32      INS steps accumulated in the cycle
 *       16  u32      measurements in the cycle (<= RP_MAX_MEAS)
 *       20  u32      bit i set: measurement i accepted
 *       24  u32      bit i set: measurement i is a range rate
 *       28  u32      baro: bit 0 set: the cycle's baro measurement was
 *                    processed (design D, a stream with baro records),
 *                    bit 1 set: it was accepted
 *       32  igi_real[RP_OUT_REALS] values, in this order:
 *             t_s,
 *             x_pre[20], sigma_pre[20]     (after the time update),
 *             x_post[20], sigma_post[20]   (after the cycle's measurements),
 *             corrected lat lon alt ve vn vu (after the measurements),
 *             per GPS measurement i < 8: predicted, residual, innov_var,
 *             norm_innov,
 *             the baro measurement: predicted, residual, innov_var, norm_innov
 *           (entries beyond n_states, beyond the measurement count, or of
 *           a baro measurement not processed: 0).
 */
#ifndef IGI_REPLAY_FORMAT_H
#define IGI_REPLAY_FORMAT_H

/* 2: 19 states (design D) and the baro measurement's block; 3: 20 states
 * (design D's c_sp) */
#define RP_FORMAT_VERSION 3u

#define RP_OUT_MAGIC "IGIRPO1"
#define RP_OUT_STATES 20u
#define RP_NAME_BYTES 16u
#define RP_OUT_HEADER_BYTES (64u + RP_OUT_STATES * RP_NAME_BYTES)
#define RP_MAX_MEAS 8u
#define RP_OUT_REALS (1u + 4u * RP_OUT_STATES + 6u + 4u * RP_MAX_MEAS + 4u)
#define RP_OUT_RECORD_BYTES(real_bytes) (32u + (real_bytes) * RP_OUT_REALS)

/* Offsets of the igi_real blocks within a record's values. */
#define RP_V_T 0u
#define RP_V_X_PRE 1u
#define RP_V_SIG_PRE (RP_V_X_PRE + RP_OUT_STATES)
#define RP_V_X_POST (RP_V_SIG_PRE + RP_OUT_STATES)
#define RP_V_SIG_POST (RP_V_X_POST + RP_OUT_STATES)
#define RP_V_NAV (RP_V_SIG_POST + RP_OUT_STATES)
#define RP_V_MEAS (RP_V_NAV + 6u)
#define RP_V_BARO (RP_V_MEAS + 4u * RP_MAX_MEAS)

/* Bits of the record's baro word (offset 28). */
#define RP_BARO_PROCESSED 1u
#define RP_BARO_ACCEPTED 2u

/* Instruction counts (target only), counts_<D>.csv: text, one line per
 * cycle, see rp_cycle.c (columns in replay_main.c). */

#endif /* IGI_REPLAY_FORMAT_H */
