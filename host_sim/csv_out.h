/*
 * csv_out.h -- the mission consumers that write the CSV outputs
 * (docs/results.md): nav_none.csv (the true trajectory and the INS's own
 * errors, one row per trajectory sample), run_<D>.csv (each filter cycle
 * before and after the measurement update) and the 54-state truth history
 * (--dump-truth).  Each writes its header at begin; the files are opened
 * and committed by the caller (output.c).
 */
#ifndef IGI_SIM_CSV_OUT_H
#define IGI_SIM_CSV_OUT_H

#include <stdio.h>

#include "mission_record.h"

typedef struct nav_csv_out {
    FILE *fp;
    const sim_traj_sample *s0;   /* the first sample: origin of the track */
} nav_csv_out;

typedef struct run_csv_out {
    FILE *fp[MIS_N_DESIGNS];     /* NULL: no file for that design */
} run_csv_out;

typedef struct truth_csv_out {
    FILE *fp;
} truth_csv_out;

/* Bind c to w writing nav_none.csv to fp. */
void nav_csv_consumer(nav_csv_out *w, FILE *fp, mis_consumer *c);

/* Bind c to w writing run_<D>.csv to fp[d] for every design d with one. */
void run_csv_consumer(run_csv_out *w, FILE *const fp[MIS_N_DESIGNS], mis_consumer *c);

/* Bind c to w writing the truth history to fp. */
void truth_csv_consumer(truth_csv_out *w, FILE *fp, mis_consumer *c);

#endif /* IGI_SIM_CSV_OUT_H */
