/* tests/outdir_test.c -- an output directory that holds one run
 * (src/core/outdir.c, issue 16 item 7): the lock, the stage, the manifest,
 * abandon leaving the directory byte for byte as it was, files written in
 * place and set aside, protected inputs, the output limit, interrupt. */
#include <dirent.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include "check.h"
#include "coning/output.h"

static const char *const ROOT = CONING_BINARY_DIR "/outdir_test.d";

static void put(const char *path, const char *text)
{
  FILE *f = fopen(path, "w");
  if (f) fputs(text, f), fclose(f);
}

static int has(const char *dir, const char *name)
{
  char p[1024];
  snprintf(p, sizeof p, "%s/%s", dir, name);
  return access(p, F_OK) == 0;
}

static void slurp(const char *path, char *buf, size_t len)
{
  FILE *f = fopen(path, "r");
  size_t n = f ? fread(buf, 1, len - 1, f) : 0;
  buf[n] = '\0';
  if (f) fclose(f);
}

/* every entry of dir (hidden ones too) with its content, into buf */
static void listing(const char *dir, char *buf, size_t len)
{
  buf[0] = '\0';
  DIR *d = opendir(dir);
  struct dirent *e;
  char names[64][256];
  int n = 0;
  while (d && (e = readdir(d)) && n < 64)
    if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
      snprintf(names[n++], 256, "%s", e->d_name);
  if (d) closedir(d);
  for (int i = 0; i < n; i++) /* sorted: readdir's order is arbitrary */
    for (int j = i + 1; j < n; j++)
      if (strcmp(names[i], names[j]) > 0) {
        char t[256];
        memcpy(t, names[i], 256);
        memcpy(names[i], names[j], 256);
        memcpy(names[j], t, 256);
      }
  for (int i = 0; i < n; i++) {
    char p[1024], c[256];
    snprintf(p, sizeof p, "%.700s/%.255s", dir, names[i]);
    slurp(p, c, sizeof c);
    snprintf(buf + strlen(buf), len - strlen(buf), "%s=%s;", names[i], c);
  }
}

static int write_file(coning_outdir *o, const char *name, const char *text,
                      coning_err *err)
{
  coning_outfile *f;
  int rc = coning_outfile_open(o, name, &f, err);
  if (rc) return rc;
  fputs(text, coning_outfile_stream(f));
  return coning_outfile_commit(f, err);
}

static void test_runs(void)
{
  char dir[512], buf[4096], before[4096], after[4096];
  snprintf(dir, sizeof dir, "%s/a", ROOT);
  coning_err err;
  /* run 1: a.csv, b.png */
  coning_outdir *o = coning_outdir_alloc(dir, &err);
  CHECK_OK(coning_outdir_begin(o, &err), &err);
  CHECK(has(dir, ".coning.lock"), "no lock");
  CHECK_OK(write_file(o, "a.csv", "1\n", &err), &err);
  CHECK(!has(dir, "a.csv"), "a committed file is visible before the end");
  CHECK_OK(write_file(o, "b.png", "png\n", &err), &err);
  CHECK_OK(coning_outdir_finish(o, "ok", &err), &err);
  coning_outdir_free(o);
  CHECK(has(dir, "a.csv") && has(dir, "b.png") && has(dir, "manifest.json"),
        "run 1 files");
  CHECK(!has(dir, ".coning.lock"), "lock left");
  char notes[600];
  snprintf(notes, sizeof notes, "%s/notes.txt", dir);
  put(notes, "mine");
  /* run 2 writes a.csv only: b.png (run 1's) goes, notes.txt stays */
  o = coning_outdir_alloc(dir, &err);
  CHECK_OK(coning_outdir_begin(o, &err), &err);
  CHECK_OK(write_file(o, "a.csv", "2\n", &err), &err);
  CHECK_OK(coning_outdir_finish(o, "numeric", &err), &err);
  coning_outdir_free(o);
  CHECK(!has(dir, "b.png"), "the previous run's b.png survived");
  CHECK(has(dir, "notes.txt"), "a file coning did not write was removed");
  char p[600];
  snprintf(p, sizeof p, "%s/manifest.json", dir);
  slurp(p, buf, sizeof buf);
  CHECK(strstr(buf, "\"status\":\t\"numeric\"") && strstr(buf, "a.csv") &&
            !strstr(buf, "b.png"),
        "manifest %s", buf);

  /* abandon: the directory byte for byte as it was, files in place and
   * set aside included */
  snprintf(p, sizeof p, "%s/journal.jsonl", dir);
  put(p, "old journal\n");
  listing(dir, before, sizeof before);
  o = coning_outdir_alloc(dir, &err);
  CHECK_OK(coning_outdir_begin(o, &err), &err);
  CHECK_OK(write_file(o, "a.csv", "3\n", &err), &err);
  char jp[600];
  CHECK_OK(coning_outdir_direct(o, "journal.jsonl", 1, jp, sizeof jp, &err),
           &err);
  slurp(jp, buf, sizeof buf);
  CHECK(!strcmp(buf, "old journal\n"), "keep: not a copy: %s", buf);
  FILE *f = fopen(jp, "a");
  if (f) fputs("appended\n", f), fclose(f);
  CHECK_OK(coning_outdir_remove(o, "notes.txt", &err), &err);
  CHECK(!has(dir, "notes.txt"), "remove");
  coning_outdir_abandon(o);
  coning_outdir_free(o);
  listing(dir, after, sizeof after);
  CHECK(!strcmp(before, after), "abandon changed the directory:\n %s\n %s",
        before, after);

  /* a directory begin() made is removed by abandon */
  char nd[600];
  snprintf(nd, sizeof nd, "%s/new/sub", ROOT);
  o = coning_outdir_alloc(nd, &err);
  CHECK_OK(coning_outdir_begin(o, &err), &err);
  CHECK_OK(write_file(o, "x.csv", "x\n", &err), &err);
  coning_outdir_free(o); /* begun, not finished: abandoned */
  snprintf(nd, sizeof nd, "%s/new", ROOT);
  CHECK(access(nd, F_OK) != 0, "the new directory was left behind");

  /* the lock: a second run is refused, touching nothing */
  coning_outdir *o1 = coning_outdir_alloc(dir, &err);
  CHECK_OK(coning_outdir_begin(o1, &err), &err);
  /* the lock is per process (POSIX record locks): a child asks */
  pid_t pid = fork();
  if (pid == 0) {
    coning_outdir *o2 = coning_outdir_alloc(dir, &err);
    int rc = coning_outdir_begin(o2, &err);
    _exit(rc == CONING_EINPUT && strstr(err.msg, "in use by another coning "
                                                 "run")
              ? 0
              : 1);
  }
  int st = -1;
  waitpid(pid, &st, 0);
  CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 0,
        "a second run took a locked directory");
  coning_outdir_abandon(o1);
  coning_outdir_free(o1);

  /* a protected input is never overwritten */
  o = coning_outdir_alloc(dir, &err);
  CHECK_OK(coning_outdir_protect(o, notes, &err), &err);
  CHECK_OK(coning_outdir_begin(o, &err), &err);
  coning_outfile *of;
  CHECK(coning_outfile_open(o, "notes.txt", &of, &err) == CONING_EINPUT &&
            strstr(err.msg, "would overwrite its input"),
        "protected: %s", err.msg);
  /* the output limit */
  coning_outdir_set_limit(o, 10);
  CHECK(write_file(o, "big.csv", "more than ten bytes\n", &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "grew past the limit"),
        "limit: %s", err.msg);
  coning_outdir_abandon(o);
  coning_outdir_free(o);
  slurp(notes, buf, sizeof buf);
  CHECK(!strcmp(buf, "mine"), "protected input changed: %s", buf);

  /* interrupt: open temporaries removed, the summary staged, finished */
  o = coning_outdir_alloc(dir, &err);
  CHECK_OK(coning_outdir_begin(o, &err), &err);
  CHECK_OK(write_file(o, "done.csv", "1\n", &err), &err);
  CHECK_OK(coning_outfile_open(o, "half.csv", &of, &err), &err);
  fputs("1,2,", coning_outfile_stream(of));
  CHECK_OK(coning_outdir_interrupt(o, "summary.json",
                                   "{\"status\": "
                                   "\"interrupted\"}\n",
                                   &err),
           &err);
  CHECK(has(dir, "done.csv") && has(dir, "summary.json") &&
            !has(dir, "half.csv") && !has(dir, "a.csv"),
        "interrupt: files");
  listing(dir, buf, sizeof buf);
  CHECK(!strstr(buf, ".tmp") && !strstr(buf, ".coning"), "interrupt left: %s",
        buf);
  /* the run, still going, commits: refused, nothing appears */
  CHECK(coning_outfile_commit(of, &err) == CONING_EIO, "commit after the end");
  CHECK(!has(dir, "half.csv"), "half.csv appeared after the interrupt");
  coning_outdir_free(o);
}

int main(void)
{
  char cmd[600];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", ROOT);
  if (system(cmd) != 0) return 1;
  mkdir(ROOT, 0777);
  test_runs();
  return check_report("outdir_test");
}
