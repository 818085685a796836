/* src/core/outdir.c -- an output directory that holds one run (issue 16).
 *
 * A run begins only once all its input has been checked. It then locks
 * DIR (DIR/.coning.lock, a POSIX record lock: a second run is refused
 * while the first holds it) and writes every file into a stage,
 * DIR/.coning-run.PID, where files are committed one by one. At the end:
 *   finish   the previous run's files (DIR/manifest.json) that this run did
 *            not write are removed, the staged files are renamed into DIR,
 *            and a new manifest lists what this run wrote, with its status
 *            (ok, numeric, interrupted ...);
 *   abandon  (an input error found late) the stage is removed and every
 *            file changed in place is put back: DIR is as before, byte for
 *            byte (a directory begin() created is removed again);
 *   interrupt (a signal, from another thread) open temporaries are
 *            removed, a summary the caller gives is staged, then finish.
 * Files that must exist in DIR while the run goes on (a sweep's journal,
 * read back by --resume after a kill) are "direct": an earlier file of the
 * same name is first moved aside into the stage, so abandon can restore it.
 * What a killed run (SIGKILL) left -- its stage, temporaries of older
 * versions (.name.tmp.PID) -- is removed by the next run that finishes. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include <cjson/cJSON.h>
#include "output_impl.h"

#define LOCK_NAME     ".coning.lock"
#define STAGE_PREFIX  ".coning-run."
#define ASIDE_NAME    ".aside"
#define MANIFEST_NAME "manifest.json"

/* ---- small lists -------------------------------------------------------- */

int coning__strlist_has(const strlist *l, const char *s)
{
  for (size_t i = 0; i < l->n; i++)
    if (!strcmp(l->v[i], s)) return 1;
  return 0;
}

int coning__strlist_add(strlist *l, const char *s)
{
  if (coning__strlist_has(l, s)) return 0;
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 16;
    char **v = realloc(l->v, cap * sizeof *v);
    if (!v) return -1;
    l->v = v;
    l->cap = cap;
  }
  if (!(l->v[l->n] = strdup(s))) return -1;
  l->n++;
  return 0;
}

static void strlist_free(strlist *l)
{
  for (size_t i = 0; i < l->n; i++)
    free(l->v[i]);
  free(l->v);
  memset(l, 0, sizeof *l);
}

static char *join(const char *a, const char *b)
{
  size_t n = strlen(a) + strlen(b) + 2;
  char *s = malloc(n);
  if (s) snprintf(s, n, "%s/%s", a, b);
  return s;
}

/* ---- plain directory ---------------------------------------------------- */

coning_outdir *coning_outdir_alloc(const char *dir, coning_err *err)
{
  coning_outdir *o = calloc(1, sizeof *o);
  if (!o || !(o->dir = strdup(dir))) {
    free(o);
    coning_errf(err, CONING_ENOMEM, "out of memory");
    return NULL;
  }
  /* "out/" and "out" are one directory (names are joined with '/') */
  for (size_t n = strlen(o->dir); n > 1 && o->dir[n - 1] == '/'; n--)
    o->dir[n - 1] = '\0';
  pthread_mutex_init(&o->mu, NULL);
  o->lock_fd = -1;
  return o;
}

void coning_outdir_free(coning_outdir *o)
{
  if (!o) return;
  if (o->state == OUTDIR_BEGUN) coning_outdir_abandon(o);
  strlist_free(&o->staged);
  strlist_free(&o->direct);
  strlist_free(&o->moved);
  strlist_free(&o->old);
  for (size_t i = 0; i < o->nprot; i++)
    free(o->prot[i].path);
  free(o->prot);
  free(o->open);
  free(o->stage);
  free(o->lock_path);
  free(o->created);
  pthread_mutex_destroy(&o->mu);
  free(o->dir);
  free(o);
}

const char *coning_outdir_path(const coning_outdir *o)
{
  return o->dir;
}

const char *coning_outdir_file(const coning_outdir *o, const char *name,
                               char *buf, size_t len)
{
  snprintf(buf, len, "%s/%s", o->dir, name);
  return buf;
}

/* mkdir -p; *created (if non-NULL) gets the top-most directory made. */
static int make_dirs(const char *dir, char **created, coning_err *err)
{
  char path[4096];
  if (strlen(dir) >= sizeof path)
    return coning_errf(err, CONING_EIO, "%s: path too long", dir);
  strcpy(path, dir);
  for (char *p = path + 1;; p++) {
    if (*p != '/' && *p != '\0') continue;
    const char c = *p;
    *p = '\0';
    if (mkdir(path, 0777) == 0) {
      if (created && !*created && !(*created = strdup(path)))
        return coning_errf(err, CONING_ENOMEM, "out of memory");
    } else if (errno == ENOTDIR) {
      return coning_errf(err, CONING_EINPUT,
                         "%s: cannot create directory: a part of the path is "
                         "a file",
                         path);
    } else if (errno != EEXIST) {
      return coning_errf(err, CONING_EIO, "%s: cannot create directory: %s",
                         path, strerror(errno));
    }
    *p = c;
    if (!c) break;
  }
  struct stat sb;
  if (stat(path, &sb) || !S_ISDIR(sb.st_mode))
    return coning_errf(err, CONING_EINPUT,
                       "%s: not a directory (--out names the directory a run "
                       "writes into)",
                       path);
  return CONING_OK;
}

int coning_outdir_ensure(coning_outdir *o, coning_err *err)
{
  return make_dirs(o->dir, NULL, err);
}

/* ---- inputs ------------------------------------------------------------- */

int coning_outdir_protect(coning_outdir *o, const char *path, coning_err *err)
{
  struct stat sb;
  if (!path || stat(path, &sb) != 0) return CONING_OK; /* not a file */
  file_id *p = realloc(o->prot, (o->nprot + 1) * sizeof *p);
  if (!p) return coning_errf(err, CONING_ENOMEM, "out of memory");
  o->prot = p;
  p[o->nprot].dev = sb.st_dev;
  p[o->nprot].ino = sb.st_ino;
  if (!(p[o->nprot].path = strdup(path)))
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  o->nprot++;
  return CONING_OK;
}

int coning__outdir_protected(const coning_outdir *o, const char *path)
{
  struct stat sb;
  if (o->nprot == 0 || stat(path, &sb) != 0) return -1;
  for (size_t i = 0; i < o->nprot; i++)
    if (o->prot[i].dev == sb.st_dev && o->prot[i].ino == sb.st_ino)
      return (int)i;
  return -1;
}

void coning_outdir_set_limit(coning_outdir *o, unsigned long long bytes)
{
  o->limit = bytes;
}

int coning__outdir_account(coning_outdir *o, unsigned long long n,
                           coning_err *err)
{
  pthread_mutex_lock(&o->mu);
  o->total += n;
  const int over = o->limit && o->total > o->limit;
  const unsigned long long lim = o->limit;
  pthread_mutex_unlock(&o->mu);
  if (over)
    return coning_errf(err, CONING_EINPUT,
                       "%s: the output grew past the limit of %.3g GiB "
                       "(%llu bytes; raise it with --max-output, or write "
                       "fewer samples: a larger run.dt_out)",
                       o->dir, (double)lim / (1 << 30), lim);
  return CONING_OK;
}

/* ---- begin: lock, stage, the previous manifest --------------------------- */

static void read_manifest(coning_outdir *o)
{
  char *path = join(o->dir, MANIFEST_NAME);
  FILE *f = path ? fopen(path, "rb") : NULL;
  free(path);
  if (!f) return;
  size_t n = 0, cap = 1 << 16;
  char *buf = malloc(cap);
  while (buf && (n += fread(buf + n, 1, cap - 1 - n, f)) == cap - 1 &&
         cap < (64u << 20)) {
    char *nb = realloc(buf, cap *= 2);
    if (!nb) free(buf);
    buf = nb;
  }
  fclose(f);
  if (!buf) return;
  buf[n] = '\0';
  cJSON *j = cJSON_Parse(buf);
  free(buf);
  const cJSON *fl = cJSON_GetObjectItemCaseSensitive(j, "files"), *it;
  cJSON_ArrayForEach(it, fl)
  {
    const cJSON *nm = cJSON_GetObjectItemCaseSensitive(it, "name");
    /* a plain name in DIR only: a manifest is data, not a list of paths
     * to delete anywhere */
    if (cJSON_IsString(nm) && nm->valuestring[0] && nm->valuestring[0] != '.' &&
        !strchr(nm->valuestring, '/'))
      coning__strlist_add(&o->old, nm->valuestring);
  }
  cJSON_Delete(j);
}

static int take_lock(coning_outdir *o, coning_err *err)
{
  if (!(o->lock_path = join(o->dir, LOCK_NAME)))
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  for (int tries = 0; tries < 20; tries++) {
    int created = 1;
    int fd = open(o->lock_path, O_RDWR | O_CREAT | O_EXCL, 0666);
    if (fd < 0 && errno == EEXIST) {
      created = 0;
      fd = open(o->lock_path, O_RDWR);
      if (fd < 0 && errno == ENOENT) continue; /* removed meanwhile */
    }
    if (fd < 0)
      return coning_errf(err, CONING_EIO, "%s: cannot create the lock: %s",
                         o->lock_path, strerror(errno));
    struct flock fl;
    memset(&fl, 0, sizeof fl);
    fl.l_type = F_WRLCK;
    fl.l_whence = SEEK_SET;
    if (fcntl(fd, F_SETLK, &fl) != 0) {
      const int busy = errno == EACCES || errno == EAGAIN;
      char pid[32] = "";
      ssize_t r = read(fd, pid, sizeof pid - 1);
      pid[r > 0 ? r : 0] = '\0';
      pid[strcspn(pid, "\n")] = '\0';
      close(fd);
      if (busy)
        return coning_errf(err, CONING_EINPUT,
                           "%s: the directory is in use by another coning "
                           "run (pid %s; lock %s): wait for it to end or "
                           "choose another --out",
                           o->dir, pid[0] ? pid : "?", LOCK_NAME);
      return coning_errf(err, CONING_EIO, "%s: cannot lock: %s", o->lock_path,
                         strerror(errno));
    }
    /* the holder before us may have removed the file between our open and
     * our lock: then we hold a lock on a name nobody sees; start again */
    struct stat a, b;
    if (fstat(fd, &a) != 0 || stat(o->lock_path, &b) != 0 ||
        a.st_ino != b.st_ino || a.st_dev != b.st_dev) {
      close(fd);
      continue;
    }
    char pid[32];
    int n = snprintf(pid, sizeof pid, "%ld\n", (long)getpid());
    if (ftruncate(fd, 0) != 0 || pwrite(fd, pid, (size_t)n, 0) != n) {
      /* the lock holds without the pid: only the message loses it */
    }
    o->lock_fd = fd;
    o->lock_created = created;
    return CONING_OK;
  }
  return coning_errf(err, CONING_EIO, "%s: cannot take the lock", o->lock_path);
}

static void drop_lock(coning_outdir *o, int remove_file)
{
  if (o->lock_fd < 0) return;
  /* unlink before close: a run that opened the old file sees another inode
   * at the path once it gets the lock, and starts again */
  if (remove_file) unlink(o->lock_path);
  close(o->lock_fd);
  o->lock_fd = -1;
}

/* Remove a directory's plain entries, then the directory. */
static void remove_tree(const char *dir)
{
  DIR *d = opendir(dir);
  struct dirent *de;
  while (d && (de = readdir(d))) {
    if (!strcmp(de->d_name, ".") || !strcmp(de->d_name, "..")) continue;
    char *p = join(dir, de->d_name);
    if (!p) continue;
    struct stat sb;
    if (lstat(p, &sb) == 0 && S_ISDIR(sb.st_mode))
      remove_tree(p);
    else
      unlink(p);
    free(p);
  }
  if (d) closedir(d);
  rmdir(dir);
}

/* begin() made DIR (and parents): remove them again, if empty */
static void remove_created(coning_outdir *o)
{
  if (!o->created) return;
  char *p = strdup(o->dir);
  for (char *s; p;) {
    rmdir(p);
    if (!strcmp(p, o->created) || !(s = strrchr(p, '/')) || s == p) break;
    *s = '\0';
  }
  free(p);
}

int coning_outdir_begin(coning_outdir *o, coning_err *err)
{
  if (o->state != OUTDIR_PLAIN)
    return coning_errf(err, CONING_EINTERNAL, "%s: run begun twice", o->dir);
  int rc = make_dirs(o->dir, &o->created, err);
  if (!rc) rc = take_lock(o, err);
  if (rc) {
    remove_created(o); /* leave no directory behind a refused run */
    return rc;
  }
  char name[64];
  snprintf(name, sizeof name, STAGE_PREFIX "%ld", (long)getpid());
  if (!(o->stage = join(o->dir, name))) {
    drop_lock(o, o->lock_created);
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  remove_tree(o->stage); /* a killed run's, under a reused pid */
  if (mkdir(o->stage, 0777) != 0) {
    rc = coning_errf(err, CONING_EIO, "%s: cannot create: %s", o->stage,
                     strerror(errno));
    drop_lock(o, o->lock_created);
    return rc;
  }
  read_manifest(o);
  o->state = OUTDIR_BEGUN;
  return CONING_OK;
}

int coning_outdir_begun(const coning_outdir *o)
{
  return o->state == OUTDIR_BEGUN;
}

const char *coning__outdir_stage(const coning_outdir *o)
{
  return o->state == OUTDIR_BEGUN ? o->stage : NULL;
}

/* ---- files in place ------------------------------------------------------ */

static int copy_file(const char *from, const char *to)
{
  FILE *a = fopen(from, "rb"), *b = a ? fopen(to, "wb") : NULL;
  char buf[1 << 16];
  size_t n;
  int bad = !a || !b;
  while (!bad && (n = fread(buf, 1, sizeof buf, a)) > 0)
    bad = fwrite(buf, 1, n, b) != n;
  if (a) bad |= ferror(a), fclose(a);
  if (b) bad |= fflush(b) != 0 || fsync(fileno(b)) != 0, bad |= fclose(b) != 0;
  return bad ? -1 : 0;
}

/* Move DIR/name into stage/.aside (once), so abandon can put it back. */
static int move_aside(coning_outdir *o, const char *name, coning_err *err)
{
  if (coning__strlist_has(&o->moved, name)) return CONING_OK;
  char *src = join(o->dir, name), *aside = join(o->stage, ASIDE_NAME);
  char *dst = aside ? join(aside, name) : NULL;
  int rc = CONING_OK;
  struct stat sb;
  if (!src || !dst) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
  } else if (lstat(src, &sb) == 0) {
    if ((mkdir(aside, 0777) != 0 && errno != EEXIST) || rename(src, dst) != 0)
      rc = coning_errf(err, CONING_EIO, "%s: cannot set aside: %s", src,
                       strerror(errno));
    else if (coning__strlist_add(&o->moved, name))
      rc = coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  free(src);
  free(aside);
  free(dst);
  return rc;
}

int coning_outdir_direct(coning_outdir *o, const char *name, int keep,
                         char *path, size_t len, coning_err *err)
{
  coning_outdir_file(o, name, path, len);
  pthread_mutex_lock(&o->mu);
  int rc = CONING_OK;
  if (o->state == OUTDIR_CLOSED) {
    rc = coning_errf(err, CONING_EIO, "%s: the run has ended", path);
  } else if (o->state == OUTDIR_BEGUN) {
    const int p = coning__outdir_protected(o, path);
    if (p >= 0) {
      rc = coning_errf(err, CONING_EINPUT,
                       "%s: this run would overwrite its input %s: choose "
                       "another --out",
                       path, o->prot[p].path);
    } else if (!coning__strlist_has(&o->direct, name)) {
      rc = move_aside(o, name, err);
      if (!rc && keep && coning__strlist_has(&o->moved, name)) {
        char *aside = join(o->stage, ASIDE_NAME);
        char *from = aside ? join(aside, name) : NULL;
        if (!from || copy_file(from, path) != 0)
          rc = coning_errf(err, CONING_EIO, "%s: cannot copy: %s", path,
                           strerror(errno));
        free(aside);
        free(from);
      }
      if (!rc && coning__strlist_add(&o->direct, name))
        rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    }
  }
  pthread_mutex_unlock(&o->mu);
  return rc;
}

int coning_outdir_remove(coning_outdir *o, const char *name, coning_err *err)
{
  char path[4096];
  coning_outdir_file(o, name, path, sizeof path);
  pthread_mutex_lock(&o->mu);
  int rc = CONING_OK;
  if (o->state == OUTDIR_BEGUN) {
    if (coning__outdir_protected(o, path) < 0) rc = move_aside(o, name, err);
  } else if (o->state == OUTDIR_PLAIN &&
             coning__outdir_protected(o, path) < 0) {
    remove(path);
  }
  pthread_mutex_unlock(&o->mu);
  return rc;
}

/* ---- the end of a run ---------------------------------------------------- */

static int is_leftover(const char *nm, long mypid)
{
  /* a killed run's stage, or an older version's temporary .name.tmp.PID */
  if (!strncmp(nm, STAGE_PREFIX, strlen(STAGE_PREFIX)))
    return strtol(nm + strlen(STAGE_PREFIX), NULL, 10) != mypid;
  const char *t = nm[0] == '.' ? strstr(nm, ".tmp.") : NULL;
  if (!t) return 0;
  t += 5;
  if (!*t) return 0;
  for (; *t; t++)
    if (*t < '0' || *t > '9') return 0;
  return 1;
}

static int write_manifest(coning_outdir *o, const char *status, coning_err *err)
{
  cJSON *j = cJSON_CreateObject();
  char when[32];
  const time_t now = time(NULL);
  struct tm tmv;
  strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", gmtime_r(&now, &tmv));
  cJSON_AddStringToObject(j, "tool", "coning");
  cJSON_AddStringToObject(j, "version", coning_version());
  cJSON_AddStringToObject(j, "status", status);
  cJSON_AddStringToObject(j, "finished", when);
  cJSON_AddStringToObject(j, "doc",
                          "the files this run wrote; the next run into this "
                          "directory removes those it does not write again");
  cJSON *fl = cJSON_AddArrayToObject(j, "files");
  const strlist *ls[2] = {&o->staged, &o->direct};
  for (int k = 0; k < 2; k++)
    for (size_t i = 0; i < ls[k]->n; i++) {
      char *p = join(o->dir, ls[k]->v[i]);
      struct stat sb;
      if (!p || stat(p, &sb) != 0) { /* a direct file never created */
        free(p);
        continue;
      }
      free(p);
      cJSON *it = cJSON_CreateObject();
      cJSON_AddStringToObject(it, "name", ls[k]->v[i]);
      cJSON_AddNumberToObject(it, "bytes", (double)sb.st_size);
      cJSON_AddItemToArray(fl, it);
    }
  char *text = cJSON_Print(j);
  cJSON_Delete(j);
  char *tmp = join(o->stage, "." MANIFEST_NAME ".tmp");
  char *dst = join(o->dir, MANIFEST_NAME);
  FILE *f = tmp ? fopen(tmp, "wb") : NULL;
  int bad = !text || !f || fputs(text, f) < 0 || fputc('\n', f) == EOF ||
            fflush(f) != 0 || fsync(fileno(f)) != 0;
  if (f) bad |= fclose(f) != 0;
  if (!bad) bad = rename(tmp, dst) != 0;
  int rc = bad ? coning_errf(err, CONING_EIO, "%s: cannot write: %s", dst,
                             strerror(errno))
               : CONING_OK;
  if (bad && tmp) unlink(tmp);
  cJSON_free(text);
  free(tmp);
  free(dst);
  return rc;
}

/* finish with o->mu held */
static int finish_locked(coning_outdir *o, const char *status, coning_err *err)
{
  int rc = CONING_OK;
  /* 1. the previous run's files this run does not replace */
  for (size_t i = 0; i < o->old.n; i++) {
    const char *nm = o->old.v[i];
    if (coning__strlist_has(&o->staged, nm) ||
        coning__strlist_has(&o->direct, nm) || !strcmp(nm, MANIFEST_NAME))
      continue;
    char *p = join(o->dir, nm);
    if (p && coning__outdir_protected(o, p) < 0) unlink(p);
    free(p);
  }
  /* 2. this run's files into place */
  for (size_t i = 0; i < o->staged.n; i++) {
    char *a = join(o->stage, o->staged.v[i]), *b = join(o->dir, o->staged.v[i]);
    if ((!a || !b || rename(a, b) != 0) && !rc)
      rc = coning_errf(err, CONING_EIO, "%s: cannot move into place: %s",
                       b ? b : o->staged.v[i], strerror(errno));
    free(a);
    free(b);
  }
  /* 3. what it wrote */
  int mrc = write_manifest(o, status, rc ? NULL : err);
  if (!rc) rc = mrc;
  /* 4. the stage (what was set aside is superseded), leftovers of killed
   * runs, the lock */
  remove_tree(o->stage);
  DIR *d = opendir(o->dir);
  struct dirent *de;
  while (d && (de = readdir(d))) {
    if (!is_leftover(de->d_name, (long)getpid())) continue;
    char *p = join(o->dir, de->d_name);
    struct stat sb;
    if (p && lstat(p, &sb) == 0 && S_ISDIR(sb.st_mode))
      remove_tree(p);
    else if (p)
      unlink(p);
    free(p);
  }
  if (d) closedir(d);
  drop_lock(o, 1);
  o->state = OUTDIR_CLOSED;
  return rc;
}

int coning_outdir_finish(coning_outdir *o, const char *status, coning_err *err)
{
  pthread_mutex_lock(&o->mu);
  int rc = o->state == OUTDIR_BEGUN ? finish_locked(o, status, err) : CONING_OK;
  pthread_mutex_unlock(&o->mu);
  return rc;
}

void coning_outdir_abandon(coning_outdir *o)
{
  pthread_mutex_lock(&o->mu);
  if (o->state != OUTDIR_BEGUN) {
    pthread_mutex_unlock(&o->mu);
    return;
  }
  /* files changed in place: this run's removed, the earlier ones back */
  for (size_t i = 0; i < o->direct.n; i++) {
    char *p = join(o->dir, o->direct.v[i]);
    if (p) unlink(p);
    free(p);
  }
  char *aside = join(o->stage, ASIDE_NAME);
  for (size_t i = 0; aside && i < o->moved.n; i++) {
    char *a = join(aside, o->moved.v[i]), *b = join(o->dir, o->moved.v[i]);
    if (a && b) rename(a, b);
    free(a);
    free(b);
  }
  free(aside);
  remove_tree(o->stage);
  drop_lock(o, o->lock_created);
  remove_created(o);
  o->state = OUTDIR_CLOSED;
  pthread_mutex_unlock(&o->mu);
}

int coning_outdir_interrupt(coning_outdir *o, const char *name,
                            const char *text, coning_err *err)
{
  pthread_mutex_lock(&o->mu);
  if (o->state != OUTDIR_BEGUN) {
    pthread_mutex_unlock(&o->mu);
    return CONING_OK;
  }
  /* the files being written stop here: their temporaries go */
  for (size_t i = 0; i < o->nopen; i++)
    unlink(o->open[i]->tmp);
  o->nopen = 0;
  int rc = CONING_OK;
  if (name && text) {
    char *p = join(o->stage, name);
    FILE *f = p ? fopen(p, "wb") : NULL;
    if (!f || fputs(text, f) < 0 || fflush(f) != 0)
      rc = coning_errf(err, CONING_EIO, "%s: cannot write: %s", name,
                       strerror(errno));
    if (f) fclose(f);
    free(p);
    if (!rc) coning__strlist_add(&o->staged, name);
  }
  int frc = finish_locked(o, "interrupted", rc ? NULL : err);
  /* closed: a file the run still commits or discards now fails quietly */
  pthread_mutex_unlock(&o->mu);
  return rc ? rc : frc;
}
