/* status.c -- names of the status codes, for logs and test messages. */
#include "igi/status.h"

const char *igi_status_name(igi_status s)
{
    switch (s) {
    case IGI_OK:               return "IGI_OK";
    case IGI_ERR_NULL:         return "IGI_ERR_NULL";
    case IGI_ERR_DIMENSION:    return "IGI_ERR_DIMENSION";
    case IGI_ERR_NONFINITE:    return "IGI_ERR_NONFINITE";
    case IGI_ERR_NOT_POSITIVE: return "IGI_ERR_NOT_POSITIVE";
    case IGI_ERR_NOT_POSDEF:   return "IGI_ERR_NOT_POSDEF";
    case IGI_ERR_RANGE:        return "IGI_ERR_RANGE";
    case IGI_ERR_ORDER:        return "IGI_ERR_ORDER";
    case IGI_ERR_DESIGN:       return "IGI_ERR_DESIGN";
    case IGI_ERR_GEOMETRY:     return "IGI_ERR_GEOMETRY";
    case IGI_ERR_NUMERIC:      return "IGI_ERR_NUMERIC";
    case IGI_ERR_ENVELOPE:     return "IGI_ERR_ENVELOPE";
    case IGI_ERR_ABI:          return "IGI_ERR_ABI";
    case IGI_ERR_TIME:         return "IGI_ERR_TIME";
    }
    return "IGI_ERR_UNKNOWN";
}
