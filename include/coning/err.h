/* coning/err.h -- error codes and the caller-owned error record.
 *
 * Every fallible function returns an int (CONING_OK on success) and, on
 * failure, fills a coning_err owned by the caller: no global errno, so
 * sweeps can run cases in threads (STYLE.md section 4).
 *
 * Thread safety: reentrant -- an error record is the caller's (one per
 * thread); coning_init once, before any threads. */
#ifndef CONING_ERR_H
#define CONING_ERR_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Codes start above 1024, which GSL reserves for applications. */
enum {
  CONING_OK = 0,
  CONING_EINPUT = 1025,    /* bad deck, unit, key or value: CLI exit 2 */
  CONING_ENUMERIC = 1026,  /* step underflow, non-finite state: CLI exit 3 */
  CONING_EIO = 1027,       /* file system: CLI exit 4 */
  CONING_ENOMEM = 1028,    /* allocation failed: CLI exit 4 */
  CONING_EINTERNAL = 1029, /* a library bug or an unexpected GSL status */
  CONING_EINTR = 1030      /* stopped by a signal (job->cancel): CLI exit
                              128 + the signal, 130 for SIGINT */
};

#define CONING_ERR_MSG   1024
#define CONING_ERR_FIELD 256

/* The message says it all for a person ("file:line:col: key: what was
 * expected, what was found"); the fields say the same for a program (the
 * Python binding's exception attributes), filled where the error is
 * raised and empty ("" / 0) where not known. */
typedef struct {
  int code;
  char msg[CONING_ERR_MSG];
  char file[CONING_ERR_FIELD];     /* the deck or data file */
  int line, col;                   /* 1-based; 0: not in the file (--set) */
  char key[CONING_ERR_FIELD];      /* dotted key path: "parameters.k3",
                                      "initial.w[1]" */
  char expected[CONING_ERR_FIELD]; /* "a positive value in kg m^2" */
} coning_err;

/* Fill err (if non-NULL) with code and a printf-style message, clearing the
 * fields; return code. */
int coning_errf(coning_err *err, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* An error about one key: err->key = key and the message "key: ...";
 * return code. Where the key is in the deck is added by the case set-up
 * (coning_case_setup), which finds it from err->key. */
int coning_errk(coning_err *err, int code, const char *key, const char *fmt,
                ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Set the structured fields (each call leaves the message as it is). */
void coning_err_set_key(coning_err *err, const char *key);
void coning_err_set_where(coning_err *err, const char *file, int line, int col);
void coning_err_set_expected(coning_err *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Prefix err->msg with a formatted context ("file:line:col: key: "); the
 * fields are kept. */
int coning_err_prefix(coning_err *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

void coning_err_clear(coning_err *err);

/* Text quoted in a message, cut to fit: s itself if short, else its first
 * 60 characters, "..." and its length (a 100 000-character --set value is
 * not echoed whole). Returns buf. */
const char *coning_err_excerpt(const char *s, char *buf, size_t len);

/* Name of a code, for messages: "input", "numeric", ... */
const char *coning_err_name(int code);

/* CLI exit status for a code: EINPUT -> 2, ENUMERIC -> 3, EINTR -> 130,
 * others -> 4. */
int coning_err_exit_status(int code);

/* Version string of the library ("0.1.0"). */
const char *coning_version(void);

/* Call once at process start, before any threads: turns off GSL's aborting
 * error handler, so that every GSL status reaches the caller, and sets
 * OpenBLAS to one thread unless the environment names a count
 * (coning_linalg_default_threads, coning/linalg.h); process-wide, numpy's
 * BLAS included where it is the same OpenBLAS (the Python package). */
void coning_init(void);

#ifdef __cplusplus
}
#endif
#endif
