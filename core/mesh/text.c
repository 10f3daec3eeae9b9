/* Text helpers for the codecs: lines, buffers, numbers, and the real formatter that
 * fits a coordinate into a fixed field at the most precision it allows.
 * Depends on libc. */
#include "text.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int mc_next_line(const char *text, size_t len, size_t *pos, unsigned long *no, mc_line *out)
{
    if (*pos >= len)
        return 0;
    size_t a = *pos;
    const char *nl = memchr(text + a, '\n', len - a);
    size_t b = nl ? (size_t)(nl - text) : len;
    *pos = nl ? b + 1 : len;
    size_t n = b - a;
    if (n && text[a + n - 1] == '\r')
        n--;
    out->p = text + a;
    out->n = n;
    out->offset = a;
    out->no = ++*no;
    return 1;
}

void mc_buf_free(mc_buf *b)
{
    if (!b)
        return;
    free(b->data);
    b->data = NULL;
    b->len = b->cap = 0;
}

int mc_buf_reserve(mc_buf *b, size_t extra)
{
    if (b->len + extra + 1 <= b->cap)
        return 1;
    size_t c = b->cap ? b->cap : 4096;
    while (c < b->len + extra + 1)
        c *= 2;
    char *q = realloc(b->data, c);
    if (!q)
        return 0;
    b->data = q;
    b->cap = c;
    return 1;
}

int mc_buf_put(mc_buf *b, const char *s, size_t n)
{
    if (!mc_buf_reserve(b, n))
        return 0;
    if (n)
        memcpy(b->data + b->len, s, n);
    b->len += n;
    b->data[b->len] = 0;
    return 1;
}

int mc_buf_puts(mc_buf *b, const char *s) { return mc_buf_put(b, s, strlen(s)); }

int mc_buf_put_padded(mc_buf *b, const char *s, size_t n, int width)
{
    size_t pad = width > 0 && (size_t)width > n ? (size_t)width - n : 0;
    if (!mc_buf_reserve(b, pad + n))
        return 0;
    memset(b->data + b->len, ' ', pad);
    memcpy(b->data + b->len + pad, s, n);
    b->len += pad + n;
    b->data[b->len] = 0;
    return 1;
}

int mc_buf_put_int(mc_buf *b, long long v, int width)
{
    char t[24];
    int n = 0;
    unsigned long long u = v < 0 ? 0ull - (unsigned long long)v : (unsigned long long)v;
    do {
        t[sizeof t - 1 - n++] = (char)('0' + u % 10);
        u /= 10;
    } while (u);
    if (v < 0)
        t[sizeof t - 1 - n++] = '-';
    return mc_buf_put_padded(b, t + sizeof t - n, (size_t)n, width);
}

int mc_buf_printf(mc_buf *b, const char *fmt, ...)
{
    char tmp[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    if (n < 0)
        return 0;
    if ((size_t)n < sizeof tmp)
        return mc_buf_put(b, tmp, (size_t)n);
    if (!mc_buf_reserve(b, (size_t)n))
        return 0;
    va_start(ap, fmt);
    vsnprintf(b->data + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
    return 1;
}

size_t mc_trim(const char **s, size_t n)
{
    const char *p = *s;
    while (n && (*p == ' ' || *p == '\t')) {
        p++;
        n--;
    }
    while (n && (p[n - 1] == ' ' || p[n - 1] == '\t' || p[n - 1] == '\r'))
        n--;
    *s = p;
    return n;
}

int mc_parse_double(const char *s, size_t n, double *out)
{
    n = mc_trim(&s, n);
    if (!n || n > 63)
        return 0;
    char tmp[64];
    memcpy(tmp, s, n);
    tmp[n] = 0;
    for (size_t i = 0; i < n; i++)
        if (tmp[i] == 'd' || tmp[i] == 'D')
            tmp[i] = 'e';
    char *end;
    double v = strtod(tmp, &end);
    if (end != tmp + n || !isfinite(v))
        return 0;
    *out = v;
    return 1;
}

int mc_parse_int(const char *s, size_t n, int64_t *out)
{
    n = mc_trim(&s, n);
    if (!n || n > 20)
        return 0;
    char tmp[24];
    memcpy(tmp, s, n);
    tmp[n] = 0;
    char *end;
    long long v = strtoll(tmp, &end, 10);
    if (end != tmp + n)
        return 0;
    *out = v;
    return 1;
}

int mc_starts_with_ci(const char *s, size_t n, const char *prefix)
{
    size_t k = strlen(prefix);
    if (n < k)
        return 0;
    for (size_t i = 0; i < k; i++)
        if (toupper((unsigned char)s[i]) != toupper((unsigned char)prefix[i]))
            return 0;
    return 1;
}

int mc_parse_nastran_real(const char *s, size_t n, double *out)
{
    n = mc_trim(&s, n);
    if (!n || n > 40)
        return 0;
    char tmp[48];
    size_t k = 0;
    /* Nastran writes "1.5-3" for 1.5e-3: a sign after a digit or point that is not
     * preceded by an E or D is an exponent. */
    for (size_t i = 0; i < n; i++) {
        char c = s[i];
        if ((c == '+' || c == '-') && i > 0) {
            char prev = s[i - 1];
            if (prev != 'e' && prev != 'E' && prev != 'd' && prev != 'D')
                tmp[k++] = 'e';
        }
        if (c == 'd' || c == 'D')
            c = 'e';
        tmp[k++] = c;
    }
    tmp[k] = 0;
    char *end;
    double v = strtod(tmp, &end);
    if (end != tmp + k || !isfinite(v))
        return 0;
    *out = v;
    return 1;
}

/* Removes trailing zeros after a decimal point (keeping the point) and a leading
 * zero before it ("0.5" -> ".5", "-0.5" -> "-.5"); returns the new length. */
static int tidy_fixed(char *t, int n)
{
    char *dot = memchr(t, '.', (size_t)n);
    if (!dot) {
        t[n++] = '.';
        t[n] = 0;
        return n;
    }
    while (n > 0 && t[n - 1] == '0' && t + n - 1 > dot)
        t[--n] = 0;
    if (t[0] == '0' && t[1] == '.' && n > 2) {
        memmove(t, t + 1, (size_t)n);
        n--;
    } else if (t[0] == '-' && t[1] == '0' && t[2] == '.' && n > 3) {
        memmove(t + 1, t + 2, (size_t)n - 1);
        n--;
    }
    return n;
}

/* Exponent form with `digits` significant digits: "1.25e-7" or Nastran's "1.25-7". */
static int format_exp(double v, int digits, int nastran, char *out, size_t cap)
{
    char e[64];
    snprintf(e, sizeof e, "%.*e", digits - 1, v);
    char *ep = strchr(e, 'e');
    int ex = atoi(ep + 1);
    *ep = 0;
    int n = tidy_fixed(e, (int)strlen(e));
    if (e[n - 1] == '.' && !nastran)
        e[--n] = 0; /* "2e5" is fine outside Nastran */
    if (ex == 0)
        return snprintf(out, cap, "%s", e);
    return snprintf(out, cap, nastran ? "%s%+d" : "%se%d", e, ex);
}

/* Fixed form with `decimals` decimals, tidied. */
static int format_fix(double v, int decimals, char *out, size_t cap)
{
    int n = snprintf(out, cap, "%.*f", decimals, v);
    return tidy_fixed(out, n);
}

int mc_format_real(double v, int width, int nastran, char *out)
{
    if (!isfinite(v) || width < 2 || width > 32)
        return 0;
    if (v == 0.0) {
        memcpy(out, "0.", 3);
        return 2;
    }
    char buf[64];
    /* wide fields: the shortest text that reads back, when %.15g already does */
    if (width >= 18) {
        snprintf(buf, sizeof buf, "%.15g", v);
        double back = strtod(buf, NULL);
        if (back == v) {
            int n;
            if (strchr(buf, 'e')) {
                n = format_exp(v, 15, nastran, buf, sizeof buf);
            } else {
                n = tidy_fixed(buf, (int)strlen(buf));
            }
            if (n <= width) {
                memcpy(out, buf, (size_t)n + 1);
                return n;
            }
        }
    }
    double a = fabs(v);
    int neg = v < 0;
    int e10 = (int)floor(log10(a)); /* a in [10^e10, 10^(e10+1)) up to rounding */
    /* fixed: integer digits, or leading zeros after the point */
    int fix_sig = -1, fix_dec = 0;
    if (e10 < 17 && e10 > -8) {
        int intd = e10 >= 0 ? e10 + 1 : 0;
        int dec = width - neg - intd - 1 + (e10 < 0 ? 1 : 0); /* "0." drops its zero */
        int sig = e10 >= 0 ? intd + dec : dec + e10 + 1;
        if (sig > 17) {
            dec -= sig - 17;
            sig = 17;
        }
        if (dec >= 0 && sig >= 1) {
            fix_sig = sig;
            fix_dec = dec;
        }
    }
    /* exponent: the mantissa takes what the sign, the point and the exponent leave */
    int eabs = abs(e10), elen = (nastran ? 1 : 1) + (e10 < 0 ? 1 : 0) + (eabs >= 100 ? 3 : eabs >= 10 ? 2 : 1);
    if (nastran)
        elen = 1 + (eabs >= 100 ? 3 : eabs >= 10 ? 2 : 1);
    int exp_sig = width - neg - 1 - elen;
    if (exp_sig > 17)
        exp_sig = 17;
    int n = 0;
    for (int attempt = 0; attempt < 3; attempt++) {
        if (fix_sig >= 1 && fix_sig >= exp_sig - 1) {
            n = format_fix(v, fix_dec, buf, sizeof buf);
            if (n <= width)
                break;
            fix_dec--; /* rounding carried into a new digit */
            fix_sig--;
            if (fix_dec < 0)
                fix_sig = -1;
            continue;
        }
        if (exp_sig < 1)
            return 0;
        n = format_exp(v, exp_sig, nastran, buf, sizeof buf);
        if (n <= width)
            break;
        exp_sig--;
    }
    if (n <= 0 || n > width)
        return 0;
    memcpy(out, buf, (size_t)n + 1);
    return n;
}
