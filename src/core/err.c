/* src/core/err.c -- the caller-owned error record (STYLE.md section 4). */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "coning/err.h"
#include "coning/linalg.h"

#ifndef CONING_VERSION
#define CONING_VERSION "0.0.0"
#endif

static void clear_fields(coning_err *err)
{
  err->file[0] = err->key[0] = err->expected[0] = '\0';
  err->line = err->col = 0;
}

int coning_errf(coning_err *err, int code, const char *fmt, ...)
{
  if (err) {
    va_list ap;
    va_start(ap, fmt);
    err->code = code;
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    clear_fields(err);
  }
  return code;
}

int coning_errk(coning_err *err, int code, const char *key, const char *fmt,
                ...)
{
  if (err) {
    /* "key: " then the message, cut to the buffer */
    int n = snprintf(err->msg, sizeof err->msg, "%s: ", key);
    if (n < 0 || (size_t)n >= sizeof err->msg) n = (int)sizeof err->msg - 1;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg + n, sizeof err->msg - (size_t)n, fmt, ap);
    va_end(ap);
    err->code = code;
    clear_fields(err);
    coning_err_set_key(err, key);
  }
  return code;
}

void coning_err_set_key(coning_err *err, const char *key)
{
  if (err) snprintf(err->key, sizeof err->key, "%s", key ? key : "");
}

void coning_err_set_where(coning_err *err, const char *file, int line, int col)
{
  if (!err) return;
  snprintf(err->file, sizeof err->file, "%s", file ? file : "");
  err->line = line;
  err->col = col;
}

void coning_err_set_expected(coning_err *err, const char *fmt, ...)
{
  if (!err) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err->expected, sizeof err->expected, fmt, ap);
  va_end(ap);
}

int coning_err_prefix(coning_err *err, const char *fmt, ...)
{
  if (!err) return 0;
  char head[CONING_ERR_MSG], old[CONING_ERR_MSG];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(head, sizeof head, fmt, ap);
  va_end(ap);
  memcpy(old, err->msg, sizeof old);
  size_t lh = strnlen(head, sizeof err->msg - 1);
  memcpy(err->msg, head, lh);
  size_t lo = strnlen(old, sizeof err->msg - 1 - lh);
  memcpy(err->msg + lh, old, lo);
  err->msg[lh + lo] = '\0';
  return err->code;
}

void coning_err_clear(coning_err *err)
{
  if (err) {
    err->code = CONING_OK;
    err->msg[0] = '\0';
    clear_fields(err);
  }
}

const char *coning_err_excerpt(const char *s, char *buf, size_t len)
{
  const size_t n = strlen(s);
  size_t keep = 60;
  if (n <= keep + 20 || len < keep + 32) {
    snprintf(buf, len, "%s", s);
    return buf;
  }
  while (keep > 0 && ((unsigned char)s[keep] & 0xC0) == 0x80)
    keep--; /* not inside a UTF-8 sequence */
  snprintf(buf, len, "%.*s... (%zu characters)", (int)keep, s, n);
  return buf;
}

const char *coning_err_name(int code)
{
  switch (code) {
  case CONING_OK:
    return "ok";
  case CONING_EINPUT:
    return "input";
  case CONING_ENUMERIC:
    return "numeric";
  case CONING_EIO:
    return "io";
  case CONING_ENOMEM:
    return "memory";
  case CONING_EINTR:
    return "interrupted";
  default:
    return "internal";
  }
}

int coning_err_exit_status(int code)
{
  switch (code) {
  case CONING_OK:
    return 0;
  case CONING_EINPUT:
    return 2;
  case CONING_ENUMERIC:
    return 3;
  case CONING_EINTR:
    return 130;
  default:
    return 4;
  }
}

const char *coning_version(void)
{
  return CONING_VERSION;
}

void coning_init(void)
{
  /* GSL's default handler aborts; "the recommended behavior for production
   * programs" is to turn it off and check every status. */
  gsl_set_error_handler_off();
  /* OpenBLAS at one thread (linalg.h says why), unless the user asked */
  coning_linalg_default_threads();
}
