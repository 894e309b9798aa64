/*
 * campaign_scn_shim.c -- TEMPORARY weak scenario_load_with (see
 * campaign_scn_shim.h): without sets it is scenario_load; a set is refused
 * as not available.  The scenario overrides' own definition replaces it at
 * link time (a strong symbol), and the merge deletes this file.
 */
#include "campaign_scn_shim.h"

#include <stdio.h>

__attribute__((weak)) int scenario_load_with(const char *path, const char *const *sets,
                                             size_t n_sets, sim_scenario *out, char *err,
                                             size_t errlen)
{
    if (n_sets == 0) {
        return scenario_load(path, out, err, errlen);
    }
    if (err != NULL && errlen > 0) {
        (void)snprintf(err, errlen, "--set '%s': scenario overrides are not available in "
                       "this build", sets != NULL && sets[0] != NULL ? sets[0] : "");
    }
    return SCN_ERR_INVALID;
}
