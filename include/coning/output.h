/* coning/output.h -- an output directory that holds one run, whose files
 * appear whole or not at all; a streaming CSV writer; the JSON run summary
 * (cJSON).
 *
 * A plain directory (library callers, tests): every file is written to
 * DIR/.name.tmp.PID and renamed over DIR/name on commit; the directory is
 * created when the first file is opened.
 *
 * A run (the CLI): coning_outdir_begin(), once all input has been checked,
 * locks DIR so that a second run into it is refused, and stages the files
 * the run commits in DIR/.coning-run.PID. coning_outdir_finish() then
 * replaces the previous run's files (those its DIR/manifest.json lists)
 * with this run's and writes a new manifest; coning_outdir_abandon() (an
 * input error found late) leaves DIR as it was, byte for byte;
 * coning_outdir_interrupt() ends the run from a signal watcher.
 *
 * Thread safety: an output directory, its files and a summary belong to one
 * thread at a time, except coning_outdir_interrupt (from a signal watcher,
 * see below); distinct directories are independent. */
#ifndef CONING_OUTPUT_H
#define CONING_OUTPUT_H

#include <stdio.h>
#include <stddef.h>
#include "coning/err.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct coning_outdir coning_outdir;
typedef struct coning_outfile coning_outfile;

coning_outdir *coning_outdir_alloc(const char *dir, coning_err *err);
/* Frees; files still open are discarded (their temporaries removed); a run
 * begun and not finished is abandoned. */
void coning_outdir_free(coning_outdir *o);
const char *coning_outdir_path(const coning_outdir *o);
/* Full path of a file in the directory, into buf. */
const char *coning_outdir_file(const coning_outdir *o, const char *name,
                               char *buf, size_t len);
/* Make sure the directory exists (creating parents). */
int coning_outdir_ensure(coning_outdir *o, coning_err *err);

/* ---- the run that owns the directory ----------------------------------- */

/* Default of the run's output limit (the CLI's --max-output): 1 GiB. A
 * run whose output is estimated above it is refused before it starts; one
 * that grows past it stops with CONING_EINPUT (and, begun, leaves DIR as
 * it was). */
#define CONING_OUTPUT_LIMIT_DEFAULT (1ull << 30)
/* 0: no limit. */
void coning_outdir_set_limit(coning_outdir *o, unsigned long long bytes);
/* An input file of the run (deck, appendage data): never overwritten or
 * removed; writing a file of its name is CONING_EINPUT. Call before
 * begin. A path that does not exist is ignored. */
int coning_outdir_protect(coning_outdir *o, const char *path, coning_err *err);
/* Create DIR, lock it (CONING_EINPUT, DIR untouched, if another run holds
 * it), make the stage, read the previous manifest. */
int coning_outdir_begin(coning_outdir *o, coning_err *err);
int coning_outdir_begun(const coning_outdir *o);
/* A file written in place, DIR/name, while the run goes on (a journal that
 * --resume reads after a kill); path receives its name. An earlier file of
 * that name is set aside (restored by abandon); keep: the new file starts
 * as a copy of it (to append to). Not begun: only the path. */
int coning_outdir_direct(coning_outdir *o, const char *name, int keep,
                         char *path, size_t len, coning_err *err);
/* Remove DIR/name (set aside until the run ends, restored by abandon). */
int coning_outdir_remove(coning_outdir *o, const char *name, coning_err *err);
/* Publish the run: remove the previous run's files it did not write again,
 * move the staged files into DIR, write DIR/manifest.json with status
 * ("ok", "numeric", "interrupted", ...), unlock. */
int coning_outdir_finish(coning_outdir *o, const char *status, coning_err *err);
/* Undo the run: DIR as before begin. */
void coning_outdir_abandon(coning_outdir *o);
/* From another thread, while the run may still be writing: remove the
 * temporaries of files still open, stage text as DIR/name (the summary),
 * finish with status "interrupted". The directory is then closed: a file
 * the run opens or commits later fails with CONING_EIO (and its temporary
 * is gone); the caller ends the process. */
int coning_outdir_interrupt(coning_outdir *o, const char *name,
                            const char *text, coning_err *err);

/* ---- what is written beside each CSV ------------------------------------
 * CONING_OUT_COLUMNS (on by default): DIR/name.columns.json, the CSV's
 * description (docs/outputs.md): per column its label (the CSV header),
 * name, unit (udunits2), meaning, and the SI unit and factor to it.
 * CONING_OUT_NETCDF: DIR/stem.nc, the same columns as netCDF-4 variables
 * with CF attributes (units, long_name) along one dimension (t for a time
 * series, else row). */
enum { CONING_OUT_COLUMNS = 1u << 0, CONING_OUT_NETCDF = 1u << 1 };
void coning_outdir_set_formats(coning_outdir *o, unsigned formats);
unsigned coning_outdir_formats(const coning_outdir *o);
/* The units system that converts a column's unit to SI in columns.json
 * (to_si); without one only the unit is written. Not owned. */
struct coning_units;
void coning_outdir_set_units(coning_outdir *o, const struct coning_units *u);
/* Where the committed file name is now (the stage while the run goes on,
 * else DIR/name), into buf; NULL if there is none. */
const char *coning_outdir_committed(coning_outdir *o, const char *name,
                                    char *buf, size_t len);

/* A CSV written without coning_csv (the sweep's results.csv) described
 * the same way: its n columns in file order. */
typedef struct {
  const char *label, *name, *unit, *meaning;
  int text; /* a text column (unit ignored) */
} coning_column;
int coning_columns_write(coning_outdir *o, const char *csvname,
                         const coning_column *cols, size_t n,
                         unsigned long long nrows, coning_err *err);

/* Name of the i-th file this run has committed so far (in order), or NULL
 * past the last; a plain directory has none. */
const char *coning_outdir_staged(coning_outdir *o, size_t i);

/* ---- files ------------------------------------------------------------- */

/* Open DIR/name for writing through a temporary. */
int coning_outfile_open(coning_outdir *o, const char *name, coning_outfile **f,
                        coning_err *err);
FILE *coning_outfile_stream(coning_outfile *f);
/* Path of the temporary (for libraries that want a file name, PLplot). */
const char *coning_outfile_tmpname(const coning_outfile *f);
/* Close the stream so another library (PLplot) can write the temporary by
 * name; commit then only renames. */
void coning_outfile_close_stream(coning_outfile *f);
/* Flush, fsync, rename over the final name; frees f. */
int coning_outfile_commit(coning_outfile *f, coning_err *err);
/* Remove the temporary; frees f. */
void coning_outfile_discard(coning_outfile *f);

/* ---- CSV ---------------------------------------------------------------- */
typedef struct coning_csv coning_csv;

/* Columns named "name_unit" (e.g. t_s, cone_deg); unit "" or "1" omitted. */
int coning_csv_open(coning_outdir *o, const char *name, size_t ncols,
                    const char *const names[], const char *const units[],
                    coning_csv **csv, coning_err *err);
/* The same with a trailing text column named text_name (rows written with
 * coning_csv_row_text). */
int coning_csv_open_text(coning_outdir *o, const char *name, size_t ncols,
                         const char *const names[], const char *const units[],
                         const char *text_name, coning_csv **csv,
                         coning_err *err);
/* The same with ntext trailing text columns (labels instead of integer
 * codes); rows: coning_csv_row_texts. */
int coning_csv_open_texts(coning_outdir *o, const char *name, size_t ncols,
                          const char *const names[], const char *const units[],
                          size_t ntext, const char *const text_names[],
                          coning_csv **csv, coning_err *err);
/* Meanings of the columns for name.columns.json: docs[0..ncols+ntext-1]
 * (numeric columns first, then the text columns), each one line; NULL
 * entries leave a column undescribed. Copied. */
int coning_csv_describe(coning_csv *csv, const char *const docs[],
                        coning_err *err);
/* Write one row of ncols values ("%.10g"); non-finite written as nan. */
int coning_csv_row(coning_csv *csv, const double v[], coning_err *err);
/* Write one row with an extra trailing text column (sweep error rows). */
int coning_csv_row_text(coning_csv *csv, const double v[], const char *text,
                        coning_err *err);
/* One row of a CSV with ntext text columns. */
int coning_csv_row_texts(coning_csv *csv, const double v[],
                         const char *const text[], coning_err *err);
int coning_csv_flush(coning_csv *csv, coning_err *err);
int coning_csv_commit(coning_csv *csv, coning_err *err);
void coning_csv_discard(coning_csv *csv);
/* The end of a CSV: commit it if rc is CONING_OK, else discard it (csv may
 * be NULL then); the final status (rc, or the commit's). */
int coning_csv_end(coning_csv *csv, int rc, coning_err *err);

/* v as the shortest decimal text that strtod() reads back to v exactly
 * (15, 16 or 17 significant digits); "nan", "inf", "-inf" otherwise.
 * For journals and tables that must reproduce a run bit for bit. */
const char *coning_format_exact(double v, char *buf, size_t len);

/* Build a CSV column label "name_unit" into buf (sanitising the unit:
 * "deg/s" -> "deg_per_s", "kg m^2" -> "kg_m2"). */
const char *coning_csv_label(const char *name, const char *unit, char *buf,
                             size_t len);

/* ---- JSON summary -------------------------------------------------------- */
/* The summary is a cJSON object; analyses add to it through these helpers or
 * directly (cJSON is a public dependency). */
struct cJSON;
typedef struct coning_summary coning_summary;

coning_summary *coning_summary_alloc(void);
void coning_summary_free(coning_summary *s);
struct cJSON *coning_summary_json(coning_summary *s);
/* The "results" object, created on first use. */
struct cJSON *coning_summary_results(coning_summary *s);
/* results[name] = { value, unit, doc } (unit/doc may be NULL). */
void coning_summary_result(coning_summary *s, const char *name, double value,
                           const char *unit, const char *doc);
void coning_summary_result_text(coning_summary *s, const char *name,
                                const char *text);
/* A named array of numbers under results. */
void coning_summary_result_array(coning_summary *s, const char *name,
                                 const double *v, size_t n, const char *unit);
/* JSON numbers, NaN and infinities (docs/outputs.md): a finite number is a
 * JSON number; NaN, +inf and -inf are the strings "NaN", "Infinity" and
 * "-Infinity" (what float() in Python, Number() in JavaScript and
 * str2double in MATLAB read back); null is "not given" (an optional
 * parameter left out); a key that is absent was not computed.
 * coning_json_number keeps a non-finite value; coning_json_print encodes
 * it so (cJSON alone would print null). cJSON_free the text. */
struct cJSON *coning_json_number(double v);
char *coning_json_print(const struct cJSON *j, int pretty);
/* The summary as JSON text, exactly as coning_summary_write() writes it
 * (pretty-printed, numbers as cJSON prints them -- the shortest text that
 * reads back to the same double -- and a final newline): for bindings,
 * which then need neither cJSON nor a file. malloc'ed; free it with
 * coning_free(). NULL: out of memory. */
char *coning_summary_text(const coning_summary *s);
/* Free text the library returned (coning_summary_text, the catalogue). */
void coning_free(void *p);
/* Write pretty-printed JSON to DIR/name through a temporary. */
int coning_summary_write(coning_summary *s, coning_outdir *o, const char *name,
                         coning_err *err);

#ifdef __cplusplus
}
#endif
#endif
