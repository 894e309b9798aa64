/*
 * campaign_scn_shim.h -- TEMPORARY: the scenario overrides' entry point
 * (scenario_load_with, declared by scenario.h once the overrides are in),
 * declared here so that igi-campaign-block builds before they are.  The
 * merge deletes this file and campaign_scn_shim.c, and campaign_main.c
 * then includes scenario.h alone.
 */
#ifndef IGI_SIM_CAMPAIGN_SCN_SHIM_H
#define IGI_SIM_CAMPAIGN_SCN_SHIM_H

#include <stddef.h>

#include "scenario.h"

#ifndef SCN_MAX_SETS
#define SCN_MAX_SETS 64
#endif

int scenario_load_with(const char *path, const char *const *sets, size_t n_sets,
                       sim_scenario *out, char *err, size_t errlen);

#endif /* IGI_SIM_CAMPAIGN_SCN_SHIM_H */
