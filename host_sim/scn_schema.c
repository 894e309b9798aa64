/*
 * scn_schema.c -- the scenario's schema: the 54 states of Table 2-1 as the file
 * names them, their physical dimensions, the units each accepts (with the
 * factor to the report's units) and the error models each may take.
 */
#include "scn_internal.h"

#include <stdio.h>
#include <string.h>

/* The 54 states: file name, physical dimension, allowed models, x0 rule. */
const state_meta scn_states[TS_COUNT] = {
    {"dlon", DIM_ANGLE, M_DYN, SIM_X0_EQ_2_16},
    {"dlat", DIM_ANGLE, M_DYN, SIM_X0_EQ_2_15},
    {"dh", DIM_LENGTH, M_DYN, SIM_X0_EQ_2_17},
    {"dve", DIM_VEL, M_DYN, SIM_X0_GIVEN},
    {"dvn", DIM_VEL, M_DYN, SIM_X0_GIVEN},
    {"dvz", DIM_VEL, M_DYN, SIM_X0_GIVEN},
    {"eps_e", DIM_ANGLE, M_DYN, SIM_X0_GIVEN},
    {"eps_n", DIM_ANGLE, M_DYN, SIM_X0_GIVEN},
    {"eps_z", DIM_ANGLE, M_DYN, SIM_X0_GIVEN},
    {"e_hsf", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"da_hat", DIM_ACCEL, M_DYN, SIM_X0_EQ_2_18},
    {"tu", DIM_LENGTH, M_RW, SIM_X0_GIVEN},
    {"bu", DIM_VEL, M_DYN, SIM_X0_GIVEN},
    {"DXf", DIM_RATE, M_SRC, SIM_X0_GIVEN},
    {"DYf", DIM_RATE, M_SRC, SIM_X0_GIVEN},
    {"DZf", DIM_RATE, M_SRC, SIM_X0_GIVEN},
    {"DXx", DIM_GSENS, M_SRC, SIM_X0_GIVEN},
    {"DXy", DIM_GSENS, M_SRC, SIM_X0_GIVEN},
    {"DYx", DIM_GSENS, M_SRC, SIM_X0_GIVEN},
    {"DYy", DIM_GSENS, M_SRC, SIM_X0_GIVEN},
    {"DZy", DIM_GSENS, M_SRC, SIM_X0_GIVEN},
    {"DZz", DIM_GSENS, M_SRC, SIM_X0_GIVEN},
    {"DXxy", DIM_G2SENS, M_SRC, SIM_X0_GIVEN},
    {"DYxy", DIM_G2SENS, M_SRC, SIM_X0_GIVEN},
    {"DZyz", DIM_G2SENS, M_SRC, SIM_X0_GIVEN},
    {"GSFx", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"GSFy", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"GSFz", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"XGy", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"XGz", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"YGx", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"YGz", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"ZGx", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"ZGy", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"ABx", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"ABy", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"ABz", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"ASFx", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"ASFy", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"ASFz", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"XAy", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"XAz", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"YAx", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"YAz", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"ZAx", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"ZAy", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"e_po", DIM_LENGTH, M_SRC, SIM_X0_GIVEN},
    {"dge", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"dgn", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"dgz", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"aging", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"tru", DIM_VEL, M_SRC, SIM_X0_GIVEN},
    {"c_sp", DIM_CSP, M_SRC, SIM_X0_GIVEN},
    {"tau_b", DIM_TIME, M_SRC, SIM_X0_GIVEN},
};

const unit_def scn_units[] = {
    {DIM_ANGLE, "rad", 1.0},
    {DIM_ANGLE, "deg", SIM_DEG},
    {DIM_ANGLE, "arcmin", SIM_ARCMIN},
    {DIM_ANGLE, "arcsec", SIM_ARCSEC},
    {DIM_RATE, "rad_s", 1.0},
    {DIM_RATE, "deg_hr", SIM_DEG_PER_HR},
    {DIM_GSENS, "rad_s_per_fps2", 1.0},
    {DIM_GSENS, "deg_hr_g", SIM_DEG_PER_HR / SIM_G_FPS2},
    {DIM_G2SENS, "rad_s_per_fps2_sq", 1.0},
    {DIM_G2SENS, "deg_hr_g2", SIM_DEG_PER_HR / (SIM_G_FPS2 * SIM_G_FPS2)},
    {DIM_ACCEL, "fps2", 1.0},
    {DIM_ACCEL, "ug", SIM_UG_FPS2},
    {DIM_LENGTH, "ft", 1.0},
    {DIM_LENGTH, "nmi", SIM_FT_PER_NMI},
    {DIM_VEL, "fps", 1.0},
    {DIM_NONE, "", 1.0},
    {DIM_NONE, "ppm", 1.0e-6},
    {DIM_CSP, "ft_per_fps_sq", 1.0},
    {DIM_TIME, "s", 1.0},
};
const size_t scn_n_units = sizeof scn_units / sizeof scn_units[0];

const char *const scn_dim_names[DIM_COUNT] = {
    "an angle", "an angular rate", "a g-sensitive drift", "a g^2-sensitive drift",
    "an acceleration", "a length", "a velocity", "a dimensionless value",
    "a static-pressure coefficient", "a time"
};

/* The report's unit each dimension is stored in (for messages). */
const char *const scn_stored_units[DIM_COUNT] = {
    "rad", "rad/s", "(rad/s)/(ft/s^2)", "(rad/s)/(ft/s^2)^2", "ft/s^2", "ft", "ft/s",
    "a ratio", "ft/(ft/s)^2", "s"
};

const char *const scn_model_names[SCN_N_MODELS] = {
    "constant", "random_walk", "markov_time", "markov_dist", "dynamic"
};
typedef char scn_models_cover_the_enum[SCN_N_MODELS == (int)SRC_DYNAMIC + 1 ? 1 : -1];

const char *const scn_x0_rule_names[SCN_N_X0_RULES] = {
    "given", "eq_2_15", "eq_2_16", "eq_2_17", "eq_2_18"
};
typedef char scn_x0_rules_cover_the_enum[SCN_N_X0_RULES == (int)SIM_X0_EQ_2_18 + 1 ? 1 : -1];

const char *scenario_model_name(sim_source_model model)
{
    return ((int)model >= 0 && (int)model < SCN_N_MODELS) ? scn_model_names[model] : NULL;
}

const char *scenario_x0_rule_name(sim_x0_rule rule)
{
    return ((int)rule >= 0 && (int)rule < SCN_N_X0_RULES) ? scn_x0_rule_names[rule] : NULL;
}

const char *scenario_state_name(int state)
{
    if (state < 0 || state >= (int)TS_COUNT) {
        return NULL;
    }
    return scn_states[state].name;
}



static const unit_def *find_unit(dim d, const char *suffix)
{
    size_t i;
    for (i = 0; i < scn_n_units; ++i) {
        if (scn_units[i].d == d && strcmp(scn_units[i].suffix, suffix) == 0) {
            return &scn_units[i];
        }
    }
    return NULL;
}

/* The file's spelling of a unit, for messages. */
const char *scn_unit_name(const unit_def *u)
{
    return u->suffix[0] != '\0' ? u->suffix : "(no unit)";
}

/* "x0_arcsec" with prefix "x0" -> unit of "arcsec"; "x0" -> unit "". */
int scn_unit_key(const char *key, const char *prefix, dim d, const unit_def **u)
{
    size_t lp = strlen(prefix);
    if (strncmp(key, prefix, lp) != 0) {
        return 0;
    }
    if (key[lp] == '\0') {
        *u = find_unit(d, "");
        return 1;
    }
    if (key[lp] != '_') {
        return 0;
    }
    *u = find_unit(d, key + lp + 1);
    return 1;
}

/* "rw_deg_hr_per_sqrt_hr" -> unit "deg_hr", per hour (per_s = 0). */
int scn_rw_key(const char *key, dim d, const unit_def **u, int *per_s)
{
    static const char hr[] = "_per_sqrt_hr", sec[] = "_per_sqrt_s";
    char mid[64];
    size_t lk = strlen(key), ls;
    const char *suf;
    if (strncmp(key, "rw", 2) != 0) {
        return 0;
    }
    if (lk >= sizeof hr - 1 && strcmp(key + lk - (sizeof hr - 1), hr) == 0) {
        suf = hr;
        *per_s = 0;
    } else if (lk >= sizeof sec - 1 && strcmp(key + lk - (sizeof sec - 1), sec) == 0) {
        suf = sec;
        *per_s = 1;
    } else {
        return 0;
    }
    ls = strlen(suf);
    if (lk - ls < 2 || lk - ls - 2 >= sizeof mid) {
        return 0;
    }
    memcpy(mid, key + 2, lk - ls - 2);
    mid[lk - ls - 2] = '\0';
    if (mid[0] == '\0') {
        *u = find_unit(d, "");
    } else if (mid[0] == '_') {
        *u = find_unit(d, mid + 1);
    } else {
        return 0;
    }
    return 1;
}

void scn_unit_list(dim d, const char *prefix, char *buf, size_t n)
{
    size_t i, used = 0;
    buf[0] = '\0';
    for (i = 0; i < scn_n_units; ++i) {
        int w;
        if (scn_units[i].d != d) {
            continue;
        }
        w = snprintf(buf + used, n - used, "%s%s%s%s", used > 0 ? ", " : "", prefix,
                     scn_units[i].suffix[0] != '\0' ? "_" : "", scn_units[i].suffix);
        if (w < 0 || (size_t)w >= n - used) {
            break;
        }
        used += (size_t)w;
    }
}
