/* tests/linalg_test.c -- the eigenproblem wrappers against matrices with
 * known spectra, their error paths, and OpenBLAS's thread count after
 * coning_init(): one thread and no worker threads left when the
 * environment names no count, the user's count when it does. The thread
 * checks run in a child started without OPENBLAS_NUM_THREADS (ctest sets
 * it for every test): OpenBLAS reads it when it is loaded. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <sys/wait.h>
#include <unistd.h>
#include "check.h"
#include "coning/coning.h"

static int nthreads_self(void)
{
  DIR *d = opendir("/proc/self/task");
  if (!d) return -1;
  int n = 0;
  for (struct dirent *e; (e = readdir(d));)
    if (e->d_name[0] != '.') n++;
  closedir(d);
  return n;
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static void test_eig(void)
{
  coning_err err;
  /* upper triangular: eigenvalues on the diagonal */
  double a[9] = {2.385, 1.1, -0.7, 0, -1.25, 3.3, 0, 0, 0.5};
  double wr[3], wi[3];
  CHECK_OK(coning_eig(3, a, wr, wi, NULL, &err), &err);
  qsort(wr, 3, sizeof *wr, cmp);
  /* dgeev is backward stable: a few ulps of the matrix norm (~4) */
  CHECK_ABS(wr[0], -1.25, 1e-13);
  CHECK_ABS(wr[1], 0.5, 1e-13);
  CHECK_ABS(wr[2], 2.385, 1e-13);
  CHECK(wi[0] == 0 && wi[1] == 0 && wi[2] == 0, "complex roots of a real "
                                                 "triangular matrix");
  /* a rotation generator: +-i w */
  double r[4] = {0, -1.7, 1.7, 0};
  CHECK_OK(coning_eig(2, r, wr, wi, NULL, &err), &err);
  CHECK_ABS(fabs(wi[0]), 1.7, 1e-14);
  CHECK_ABS(wr[0], 0.0, 1e-14);
  /* K x = w^2 M x with diagonal K, M: w^2 = k/m, ascending */
  double k[4] = {9.0, 0, 0, 2.0}, m[4] = {4.0, 0, 0, 8.0}, w2[2];
  CHECK_OK(coning_eig_sym_gen(2, k, m, w2, &err), &err);
  CHECK_REL(w2[0], 0.25, 1e-14);
  CHECK_REL(w2[1], 2.25, 1e-14);
  /* a mass matrix that is not positive definite */
  double k2[4] = {1, 0, 0, 1}, m2[4] = {1, 0, 0, -1};
  CHECK(coning_eig_sym_gen(2, k2, m2, w2, &err) == CONING_ENUMERIC &&
            strstr(err.msg, "not positive definite"),
        "indefinite M: %s", err.msg);
  /* M^-1 A with M = 2 I: half of A's eigenvalues; singular M rejected */
  double aa[4] = {3.0, 0, 0, -5.0}, mm[4] = {2, 0, 0, 2};
  CHECK_OK(coning_eig_mass(2, aa, mm, wr, wi, NULL, &err), &err);
  qsort(wr, 2, sizeof *wr, cmp);
  CHECK_ABS(wr[0], -2.5, 1e-14);
  CHECK_ABS(wr[1], 1.5, 1e-14);
  double ab[4] = {1, 2, 3, 4}, ms[4] = {1, 2, 2, 4};
  CHECK(coning_eig_mass(2, ab, ms, wr, wi, NULL, &err) == CONING_ENUMERIC &&
            strstr(err.msg, "singular"),
        "singular M: %s", err.msg);
}

/* In the child: print "threads <openblas count> <process threads>". */
static int child_report(void)
{
  coning_init();
  printf("threads %d %d\n", coning_linalg_threads(), nthreads_self());
  return 0;
}

/* Run this program as a child with OPENBLAS_NUM_THREADS set to val (NULL:
 * unset); parse its report. */
static int run_child(const char *self, const char *val, int *blas, int *tasks)
{
  int fd[2];
  if (pipe(fd)) return -1;
  pid_t pid = fork();
  if (pid == 0) {
    dup2(fd[1], 1);
    close(fd[0]);
    if (val)
      setenv("OPENBLAS_NUM_THREADS", val, 1);
    else
      unsetenv("OPENBLAS_NUM_THREADS");
    unsetenv("GOTO_NUM_THREADS");
    execl(self, self, "--child", (char *)NULL);
    _exit(127);
  }
  close(fd[1]);
  char buf[128] = {0};
  ssize_t n = read(fd[0], buf, sizeof buf - 1);
  close(fd[0]);
  int st;
  waitpid(pid, &st, 0);
  return n > 0 && sscanf(buf, "threads %d %d", blas, tasks) == 2 ? 0 : -1;
}

static void test_threads(const char *self)
{
  long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
  int blas = -1, tasks = -1;
  CHECK(run_child(self, NULL, &blas, &tasks) == 0, "child failed");
  /* the library's default: one BLAS thread, none of OpenBLAS's workers
   * left (the process has only its main thread) */
  CHECK(blas == 1 && tasks == 1, "default: OpenBLAS %d threads, process %d",
        blas, tasks);
  if (ncpu >= 2) {
    CHECK(run_child(self, "2", &blas, &tasks) == 0, "child failed");
    CHECK(blas == 2, "OPENBLAS_NUM_THREADS=2 not respected: %d", blas);
  }
}

int main(int argc, char **argv)
{
  if (argc > 1 && !strcmp(argv[1], "--child")) return child_report();
  coning_init();
  test_eig();
  test_threads(argv[0]);
  return check_report("linalg");
}
