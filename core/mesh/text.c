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

/* Formats v with p significant digits in the shortest of its fixed and exponent
 * forms; returns the length written to out (cap bytes). */
static int format_sig(double v, int p, int nastran, char *out, size_t cap)
{
    char e[48];
    snprintf(e, sizeof e, "%.*e", p - 1, v);
    /* split mantissa and exponent */
    char *ep = strchr(e, 'e');
    int ex = atoi(ep + 1);
    *ep = 0;
    char mant[56];
    snprintf(mant, sizeof mant, "%s", e);
    /* exponent form: strip trailing zeros of the mantissa fraction */
    char *dot = strchr(mant, '.');
    if (dot) {
        char *z = mant + strlen(mant) - 1;
        while (z > dot && *z == '0')
            *z-- = 0;
    } else if (nastran) {
        strcat(mant, ".");
    }
    char expf[80];
    if (ex == 0)
        snprintf(expf, sizeof expf, "%s", mant);
    else if (nastran)
        snprintf(expf, sizeof expf, "%s%+d", mant, ex);
    else
        snprintf(expf, sizeof expf, "%se%d", mant, ex);
    /* fixed form with the same significant digits */
    char fix[48] = {0};
    int have_fix = 0;
    if (ex >= -6 && ex < 17) {
        int dec = p - 1 - ex;
        if (dec < 0)
            dec = 0;
        snprintf(fix, sizeof fix, "%.*f", dec, v);
        char *d2 = strchr(fix, '.');
        if (d2) {
            char *z = fix + strlen(fix) - 1;
            while (z > d2 && *z == '0')
                *z-- = 0;
        } else {
            strcat(fix, ".");
        }
        /* a leading "0." may drop its zero: "-0.5" -> "-.5" (all readers take it) */
        if (fix[0] == '0' && fix[1] == '.' && fix[2])
            memmove(fix, fix + 1, strlen(fix));
        else if (fix[0] == '-' && fix[1] == '0' && fix[2] == '.' && fix[3])
            memmove(fix + 1, fix + 2, strlen(fix + 1));
        have_fix = 1;
    }
    const char *best = expf;
    if (have_fix && strlen(fix) <= strlen(expf))
        best = fix;
    return snprintf(out, cap, "%s", best);
}

int mc_format_real(double v, int width, int nastran, char *out)
{
    if (!isfinite(v) || width < 1 || width > 32)
        return 0;
    if (v == 0.0) {
        if (width < 2)
            return 0;
        memcpy(out, "0.", 3);
        return 2;
    }
    char buf[48];
    /* round-trip holds for every p >= p_min and fitting for every p <= p_max; the
     * answer is p_min when it fits, else p_max. Both found by bisection. */
    int lo = 1, hi = 17;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        format_sig(v, mid, nastran, buf, sizeof buf);
        double back;
        if (mc_parse_nastran_real(buf, strlen(buf), &back) && back == v)
            hi = mid;
        else
            lo = mid + 1;
    }
    int p_min = lo;
    int n = format_sig(v, p_min, nastran, buf, sizeof buf);
    if (n <= width) {
        memcpy(out, buf, (size_t)n + 1);
        return n;
    }
    lo = 1;
    hi = p_min - 1;
    int found = 0;
    while (lo <= hi) {
        int mid = (lo + hi) / 2;
        int k = format_sig(v, mid, nastran, buf, sizeof buf);
        if (k <= width) {
            found = mid;
            lo = mid + 1;
        } else {
            hi = mid - 1;
        }
    }
    if (!found)
        return 0;
    n = format_sig(v, found, nastran, buf, sizeof buf);
    memcpy(out, buf, (size_t)n + 1);
    return n;
}
