/*
 * scenario_json.h -- what scenario_load() read, as one JSON document: the
 * one scenario reader's values for other programs (igi-sim
 * --dump-scenario-json; the Python tools read the scenario this way, never
 * with a parser of their own).
 *
 * Every field of sim_scenario, in the report's units, the unit in each key
 * (an error source's values are in its state's unit, docs/scenario.md);
 * numbers printed with %.17g, so that each double reads back exactly; an
 * optional field the file did not give is null.  Layout: docs/scenario.md.
 */
#ifndef IGI_SIM_SCENARIO_JSON_H
#define IGI_SIM_SCENARIO_JSON_H

#include <stdio.h>

#include "scenario.h"

/* Write sc to fp as JSON (a newline at the end).  Returns SCN_OK,
 * SCN_ERR_ARG (NULL sc or fp) or SCN_ERR_IO (the stream reports a write
 * error). */
int scenario_json_write(const sim_scenario *sc, FILE *fp);

#endif /* IGI_SIM_SCENARIO_JSON_H */
