/* tests/limits_test.c -- checked sample counts, strides and physical bounds
 * (src/core/limits.c, issue 16 items 1, 5, 8). */
#include <float.h>
#include <stdint.h>
#include <string.h>
#include "check.h"
#include "coning/coning.h"

static void test_counts(void)
{
  coning_err err;
  size_t n = 7;
  /* 600 s at 0.1 s: 6000 intervals, +3 slots */
  CHECK_OK(coning_sample_count(NULL, "run.dt_out", "run.t_end", 600, 0.1, 3, &n,
                               &err),
           &err);
  CHECK(n == 6003, "n %zu", n);
  /* the limit itself is allowed, one interval more is not */
  CHECK_OK(coning_sample_count(NULL, "run.dt_out", "run.t_end", 1e8, 1.0, 0, &n,
                               &err),
           &err);
  CHECK(n == 100000000u, "n %zu", n);
  CHECK(coning_sample_count(NULL, "run.dt_out", "run.t_end", 1e8 + 1, 1.0, 0,
                            &n, &err) == CONING_EINPUT &&
            n == 0 && strstr(err.msg, "more than 1e+08"),
        "1e8 + 1: %s", err.msg);
  /* what overflowed size_t, divided by zero or was not a number */
  static const double bad[][2] = {{256204778801521568.0, 1.0},
                                  {3e18, 0.05},
                                  {1e30, 0.002},
                                  {600, 1e-20},
                                  {600, 0},
                                  {600, -1},
                                  {NAN, 1},
                                  {INFINITY, 1},
                                  {600, NAN},
                                  {-5, 1}};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
    CHECK(coning_sample_count(NULL, "run.dt_out", "run.t_end", bad[i][0],
                              bad[i][1], 2, &n, &err) == CONING_EINPUT &&
              strstr(err.msg, "run.dt_out"),
          "%g over %g accepted (n %zu)", bad[i][0], bad[i][1], n);
  /* strides: never 0 (the SIGFPE of k % stride), never an overflowed cast */
  CHECK(coning_sample_stride(0, 20000) == 1, "0 samples");
  CHECK(coning_sample_stride(20000, 20000) == 1, "cap");
  CHECK(coning_sample_stride(20001, 20000) == 2, "cap + 1");
  CHECK(coning_sample_stride(5e31, 20000) == SIZE_MAX / 2, "huge");
  CHECK(coning_sample_stride(INFINITY, 20000) == SIZE_MAX / 2, "inf");
  CHECK(coning_sample_stride(NAN, 20000) == SIZE_MAX / 2, "nan");
  CHECK(coning_sample_stride(100, 0) == 100, "cap 0");
}

static void test_physical(void)
{
  /* a thin plate reaches the bound (I33 = I11 + I22): allowed */
  CHECK(coning_triangle_violation(1.25, 2.5, 3.75) == -1, "plate");
  CHECK(coning_triangle_violation(10000, 2440.47, 1030.42) == 0, "I11");
  CHECK(coning_triangle_violation(1, 5, 1) == 1, "I22");
  CHECK(coning_triangle_violation(1623.19, 1623.19, 5000) == 2, "I33");
  CHECK(coning_triangle_violation(NAN, 1, 1) == 0, "nan");
  /* Bessel: the baseline's translation mode carries 57 % of the mass;
   * the 3333 is refused, 1 + 1e-4 (printed data) is not */
  const double P = 14.974301207940194, mass = 392.57598901085117;
  CHECK(coning_modal_share_excess(&P, 1, 1, mass) == 0, "baseline");
  const double Pb = sqrt(3333 * mass);
  CHECK_REL(coning_modal_share_excess(&Pb, 1, 1, mass), 3333, 1e-12);
  const double Pr[2] = {sqrt(0.5 * mass), sqrt(0.50005 * mass)};
  CHECK(coning_modal_share_excess(Pr, 2, 1, mass) == 0, "rounded data");
  const double z = 0;
  CHECK(coning_modal_share_excess(&z, 1, 1, 0) == 0, "empty");
}

static void test_bytes(void)
{
  unsigned long long b;
  CHECK(coning_parse_bytes("2G", &b) == 0 && b == 2ull << 30, "2G %llu", b);
  CHECK(coning_parse_bytes("500M", &b) == 0 && b == 500ull << 20, "500M");
  CHECK(coning_parse_bytes("10KiB", &b) == 0 && b == 10240, "10KiB");
  CHECK(coning_parse_bytes("3e9", &b) == 0 && b == 3000000000ull, "3e9");
  CHECK(coning_parse_bytes("none", &b) == 0 && b == 0, "none");
  static const char *const bad[] = {"", "lots", "-1G", "0", "5X", "1e30", "G"};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
    CHECK(coning_parse_bytes(bad[i], &b) != 0, "\"%s\" accepted", bad[i]);
  char buf[32];
  CHECK(
      !strcmp(coning_format_bytes(1.5 * (1 << 30), buf, sizeof buf), "1.5 GiB"),
      "%s", buf);
  CHECK(!strcmp(coning_format_bytes(800, buf, sizeof buf), "800 bytes"), "%s",
        buf);
}

int main(void)
{
  coning_init();
  test_counts();
  test_physical();
  test_bytes();
  return check_report("limits_test");
}
