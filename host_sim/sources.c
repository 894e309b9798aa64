/*
 * sources.c -- the budget's error sources and their groups (sources.h).
 */
#include "sources.h"

#include <stdio.h>
#include <string.h>

#include "scenario.h"

static const char *const group_names[SRC_N_GROUPS] = {
    "initial navigation", "gyro", "accelerometer", "gravity", "altimeter e_po",
    "altimeter e_hsf", "altimeter c_sp", "altimeter tau_b", "clock", "measurement noise"};

const char *budget_group_name(int i)
{
    return (i >= 0 && i < SRC_N_GROUPS) ? group_names[i] : NULL;
}

const char *budget_state_group(int i)
{
    if (i < 0 || i >= TS_COUNT) {
        return NULL;
    }
    if (i <= TS_EPS_Z || i == TS_DAHAT) {
        return group_names[0];
    }
    if (i >= TS_DXF && i <= TS_ZGY) {
        return group_names[1];
    }
    if (i >= TS_ABX && i <= TS_ZAY) {
        return group_names[2];
    }
    if (i >= TS_DGE && i <= TS_DGZ) {
        return group_names[3];
    }
    switch (i) {
    case TS_EPO:
        return group_names[4];
    case TS_EHSF:
        return group_names[5];
    case TS_CSP:
        return group_names[6];
    case TS_TAUB:
        return group_names[7];
    default:
        return group_names[8];      /* tu, bu, aging, tru */
    }
}

/* 1 when state i has a drawn initial value and a driving noise. */
static int has_both(const tl_ctx *c, int i)
{
    int j, drawn = 0, noise = 0;
    for (j = 0; j < c->n_drawn; ++j) {
        drawn |= c->drawn_state[j] == i;
    }
    for (j = 0; j < c->n_noise; ++j) {
        noise |= c->noise_state[j] == i;
    }
    return drawn && noise;
}

static void put(budget_source out[], size_t cap, size_t n, const char *name, const char *group,
                src_kind kind, int state)
{
    budget_source *b;
    if (n >= cap) {
        return;
    }
    b = &out[n];
    memset(b, 0, sizeof *b);
    (void)snprintf(b->name, sizeof b->name, "%s", name);
    (void)snprintf(b->group, sizeof b->group, "%s", group);
    b->kind = kind;
    b->state = state;
}

size_t budget_sources(const tl_ctx *c, budget_source out[], size_t cap)
{
    char name[32];
    size_t n = 0;
    int j;
    if (c == NULL) {
        return 0;
    }
    for (j = 0; j < c->n_drawn; ++j) {
        int i = c->drawn_state[j];
        (void)snprintf(name, sizeof name, "%s%s", scenario_state_name(i),
                       has_both(c, i) ? " (initial)" : "");
        put(out, cap, n++, name, budget_state_group(i), SRC_K_INITIAL, i);
    }
    for (j = 0; j < c->n_noise; ++j) {
        int i = c->noise_state[j];
        (void)snprintf(name, sizeof name, "%s%s", scenario_state_name(i),
                       has_both(c, i) ? " (noise)" : "");
        put(out, cap, n++, name, budget_state_group(i), SRC_K_NOISE, i);
    }
    put(out, cap, n++, "pr noise", group_names[9], SRC_K_MEAS, -1);
    put(out, cap, n++, "rr noise", group_names[9], SRC_K_MEAS, -1);
    put(out, cap, n++, "baro noise", group_names[9], SRC_K_MEAS, -1);
    return n;
}
