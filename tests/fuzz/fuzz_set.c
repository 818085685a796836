/* tests/fuzz/fuzz_set.c -- any bytes as --set assignments (one a line) on
 * the flagship deck, then the case setup (issue 16: ".=5" did nothing, long
 * values were echoed whole, "20 20 N m s/rad" was 400). Must never crash,
 * leak or read out of bounds; every rejection carries a message, and a
 * value that is quoted in a message is cut to fit. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "coning/coning.h"

static const char deck[] =
    "model: aec_bearing\n"
    "parameters:\n"
    "  m: \"751.97 kg\"\n  m_rotor: \"13.32 kg\"\n  b: \"44.2 cm\"\n"
    "  b_rotor: \"9.6 cm\"\n  I11: \"117.12 kg m^2\"\n"
    "  I22: \"118.88 kg m^2\"\n  I33: \"136.63 kg m^2\"\n"
    "  A: \"1.80 kg m^2\"\n  C: \"3.59 kg m^2\"\n  beta: \"1.75 kg m^2\"\n"
    "  gamma: \"0.32 N m s/rad\"\n  sigma0: \"37.70 rad/s\"\n"
    "  stiffness: cubic\n  k3: \"1.0445e10 N m/rad^3\"\n"
    "  c: \"20.5 N m s/rad\"\n  rho_bar: 0.0379\n"
    "initial:\n  cone: \"0.1 deg\"\n"
    "analysis: simulate\n"
    "run:\n  t_end: \"3 min\"\n  dt_out: \"0.5 s\"\n";

static coning_units *units;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  if (!units) {
    coning_init();
    units = coning_units_alloc(NULL);
    if (!units) abort();
  }
  if (size > 1 << 16) return 0;
  char *text = malloc(size + 1);
  if (!text) return 0;
  memcpy(text, data, size);
  text[size] = '\0';
  coning_err err;
  coning_deck *d = NULL;
  if (coning_deck_parse(&d, "fuzz_set.yaml", deck, sizeof deck - 1, &err))
    abort(); /* the fixed deck is good */
  int rc = 0;
  for (char *save = NULL, *a = strtok_r(text, "\n", &save); a && !rc;
       a = strtok_r(NULL, "\n", &save)) {
    err.msg[0] = '\0';
    rc = coning_deck_set(d, a, &err);
    if (rc && !err.msg[0]) abort(); /* a rejection without a message */
  }
  if (!rc) {
    coning_case c;
    err.msg[0] = '\0';
    rc = coning_case_setup(&c, d, units, &err);
    if (!rc)
      coning_case_release(&c);
    else if (!err.msg[0])
      abort();
  }
  /* a message quotes at most an excerpt of what it was given */
  if (rc && strlen(err.msg) >= CONING_ERR_MSG - 1 && size > CONING_ERR_MSG)
    abort();
  coning_deck_free(d);
  free(text);
  return 0;
}
