/* The built-in sedan: a parametric body-in-white quad shell mesh. The side profile is
 * a polyline with circular fillets; a band swept along it across the width (with
 * rounded shoulders) makes the nose, hood, glass, roof, deck and tail; two side blocks
 * bounded by the band's edges and a bottom line with the wheel arches cut out make
 * the sides. Each block is structured: transfinite interpolation, then Winslow
 * smoothing (Thompson, Warsi & Mastin, "Numerical grid generation", 1985) so the side
 * elements stay near-orthogonal where the panel narrows over the arches.
 * Depends on mc/templates.h, mc/mesh.h, mc/quality.h and libm. */
#include "mc/templates.h"
#include "mc/quality.h"

#include <math.h>
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include <stdlib.h>
#include <string.h>

const char *const mc_sedan_codes[MC_SEDAN_CODE_COUNT] = {
    "front_bottom", "nose", "hood_front", "windshield_base", "roof_front", "roof_rear", "deck", "tail",
    "rear_bottom", "front_arch", "rear_arch", "front_arch_front", "front_arch_rear", "rear_arch_front",
    "rear_arch_rear"};

/* ---- 2-D paths of lines and arcs, evaluated by arc length ---- */

typedef struct prim {
    int arc;
    double a[2], b[2];        /* line ends */
    double c[2], r, t0, sweep; /* arc: centre, radius, start angle, signed sweep */
    double len;
} prim;

#define MAX_PRIMS 40
typedef struct path {
    prim p[MAX_PRIMS];
    int n;
    double total;
} path;

static void path_line(path *ph, const double *a, const double *b)
{
    prim *q = &ph->p[ph->n++];
    memset(q, 0, sizeof *q);
    memcpy(q->a, a, sizeof q->a);
    memcpy(q->b, b, sizeof q->b);
    q->len = hypot(b[0] - a[0], b[1] - a[1]);
    ph->total += q->len;
}

static void path_arc(path *ph, const double *c, double r, double t0, double sweep)
{
    prim *q = &ph->p[ph->n++];
    memset(q, 0, sizeof *q);
    q->arc = 1;
    memcpy(q->c, c, sizeof q->c);
    q->r = r;
    q->t0 = t0;
    q->sweep = sweep;
    q->len = fabs(sweep) * r;
    ph->total += q->len;
}

/* Point and unit tangent at arc length s (clamped to the path). */
static void path_eval(const path *ph, double s, double *pt, double *tan)
{
    if (s < 0)
        s = 0;
    int i = 0;
    while (i < ph->n - 1 && s > ph->p[i].len) {
        s -= ph->p[i].len;
        i++;
    }
    const prim *q = &ph->p[i];
    if (s > q->len)
        s = q->len;
    if (!q->arc) {
        double u = q->len > 0 ? s / q->len : 0;
        pt[0] = q->a[0] + u * (q->b[0] - q->a[0]);
        pt[1] = q->a[1] + u * (q->b[1] - q->a[1]);
        if (tan) {
            tan[0] = (q->b[0] - q->a[0]) / q->len;
            tan[1] = (q->b[1] - q->a[1]) / q->len;
        }
    } else {
        double sg = q->sweep >= 0 ? 1 : -1;
        double t = q->t0 + sg * s / q->r;
        pt[0] = q->c[0] + q->r * cos(t);
        pt[1] = q->c[1] + q->r * sin(t);
        if (tan) {
            tan[0] = -sg * sin(t);
            tan[1] = sg * cos(t);
        }
    }
}

/* Builds a path through vertices v (m of them) with fillets of radius R[i] at the
 * interior vertices; mid[i] receives the arc length of each vertex's feature point
 * (the fillet's middle; the ends for the first and last). Returns 0 if a fillet does
 * not fit its segments. */
static int fillet_path(const double (*v)[2], const double *R, int m, path *ph, double *mid)
{
    memset(ph, 0, sizeof *ph);
    double cur[2] = {v[0][0], v[0][1]};
    mid[0] = 0;
    double prev_t = 0;
    for (int i = 1; i < m - 1; i++) {
        double d1[2] = {v[i][0] - v[i - 1][0], v[i][1] - v[i - 1][1]};
        double d2[2] = {v[i + 1][0] - v[i][0], v[i + 1][1] - v[i][1]};
        double l1 = hypot(d1[0], d1[1]), l2 = hypot(d2[0], d2[1]);
        d1[0] /= l1;
        d1[1] /= l1;
        d2[0] /= l2;
        d2[1] /= l2;
        double cr = d1[0] * d2[1] - d1[1] * d2[0];
        double dt = d1[0] * d2[0] + d1[1] * d2[1];
        double theta = atan2(fabs(cr), dt);
        double t = R[i] * tan(theta / 2);
        if (t + prev_t > l1 + 1e-9 || t > l2)
            return 0;
        double T1[2] = {v[i][0] - t * d1[0], v[i][1] - t * d1[1]};
        path_line(ph, cur, T1);
        double sg = cr >= 0 ? 1 : -1;
        double nrm[2] = {-sg * d1[1], sg * d1[0]}; /* towards the centre */
        double c[2] = {T1[0] + R[i] * nrm[0], T1[1] + R[i] * nrm[1]};
        double t0 = atan2(T1[1] - c[1], T1[0] - c[0]);
        double before = ph->total;
        path_arc(ph, c, R[i], t0, sg * theta);
        mid[i] = before + 0.5 * R[i] * theta;
        cur[0] = v[i][0] + t * d2[0];
        cur[1] = v[i][1] + t * d2[1];
        prev_t = t;
    }
    path_line(ph, cur, v[m - 1]);
    mid[m - 1] = ph->total;
    return 1;
}

/* ---- the body's geometry ---- */

enum { P_FRONT_BOTTOM, P_NOSE, P_HOOD_FRONT, P_WS_BASE, P_ROOF_FRONT, P_ROOF_REAR, P_DECK, P_TAIL, P_REAR_BOTTOM, P_COUNT };

typedef struct body {
    mc_sedan_params p;
    path top;            /* upper profile P, front bottom to rear bottom, clockwise */
    double feat_s[P_COUNT];
    double r;            /* shoulder radius */
    double arch_c[2][2]; /* arch centres (x, z) */
    double arch_r;
    double sill_z;
    double arch_end_x[2][2]; /* [front/rear][front end / rear end] */
    path bottom;         /* B: from Q(0) forward end to Q(end), along the bottom */
    double bottom_pin_s[8];  /* Q(0), FAF, FA top, FAR, RAF, RA top, RAR, Q(end) */
} body;

static void defaults(mc_sedan_params *p)
{
    if (p->length_mm <= 0) p->length_mm = 4700;
    if (p->width_mm <= 0) p->width_mm = 1800;
    if (p->height_mm <= 0) p->height_mm = 1420;
    if (p->wheelbase_mm <= 0) p->wheelbase_mm = 2800 * p->length_mm / 4700;
    if (p->arch_radius_mm <= 0) p->arch_radius_mm = 345;
    if (p->shoulder_radius_mm <= 0) p->shoulder_radius_mm = 60;
    if (p->target_nodes == 0) p->target_nodes = 100000;
}

/* Q(s) = P(s) - r n(s): the side's upper edge, inset from the profile by the shoulder. */
static void eval_q(const body *b, double s, double *q)
{
    double pt[2], t[2];
    path_eval(&b->top, s, pt, t);
    double n[2] = {-t[1], t[0]}; /* outward for a clockwise path */
    q[0] = pt[0] - b->r * n[0];
    q[1] = pt[1] - b->r * n[1];
}

static mc_status build_body(const mc_sedan_params *in, body *b)
{
    memset(b, 0, sizeof *b);
    b->p = *in;
    defaults(&b->p);
    const mc_sedan_params *p = &b->p;
    if (p->target_nodes < 3000 || p->target_nodes > 20000000 || p->length_mm < 500 || p->width_mm < 200 ||
        p->height_mm < 300)
        return MC_ERR_RANGE;
    double sx = p->length_mm / 4700, sz = p->height_mm / 1420;
    const double v[P_COUNT][2] = {{70 * sx, 240 * sz},    {0, 470 * sz},           {80 * sx, 780 * sz},
                                  {1550 * sx, 960 * sz},  {2250 * sx, 1420 * sz},  {3150 * sx, 1410 * sz},
                                  {3950 * sx, 1070 * sz}, {4680 * sx, 1030 * sz},  {4630 * sx, 320 * sz}};
    double smin = sx < sz ? sx : sz;
    const double R[P_COUNT] = {0, 140 * smin, 150 * smin, 200 * smin, 350 * smin, 350 * smin, 200 * smin, 120 * smin, 0};
    b->r = p->shoulder_radius_mm;
    if (b->r >= 120 * smin || 2 * b->r >= p->width_mm)
        return MC_ERR_RANGE;
    if (!fillet_path(v, R, P_COUNT, &b->top, b->feat_s))
        return MC_ERR_RANGE;
    /* arches */
    b->arch_r = p->arch_radius_mm;
    b->sill_z = 220 * sz;
    double xf = 950 * sx, xr = xf + p->wheelbase_mm, zc = 300 * sz;
    double dz = b->sill_z - zc;
    if (b->arch_r <= fabs(dz) + 10)
        return MC_ERR_RANGE;
    double dx = sqrt(b->arch_r * b->arch_r - dz * dz);
    b->arch_c[0][0] = xf;
    b->arch_c[0][1] = zc;
    b->arch_c[1][0] = xr;
    b->arch_c[1][1] = zc;
    double q0[2], qe[2];
    eval_q(b, 0, q0);
    eval_q(b, b->top.total, qe);
    if (xf - dx <= q0[0] + 50 || xr + dx >= qe[0] - 50 || xf + dx >= xr - dx - 100)
        return MC_ERR_RANGE;
    /* the hood must clear the front arch: Q above the arch top by a panel's height */
    for (int a = 0; a < 2; a++) {
        double top_z = zc + b->arch_r, best = 1e30;
        for (int k = 0; k <= 400; k++) {
            double s = b->top.total * k / 400.0, q[2];
            eval_q(b, s, q);
            if (fabs(q[0] - b->arch_c[a][0]) < 30 && q[1] > 0.5 * p->height_mm && q[1] - top_z < best)
                best = q[1] - top_z;
        }
        if (best < 60)
            return MC_ERR_RANGE;
    }
    /* bottom line B from Q(0) rearward to Q(end) */
    memset(&b->bottom, 0, sizeof b->bottom);
    double faf[2] = {xf - dx, b->sill_z}, far_[2] = {xf + dx, b->sill_z};
    double raf[2] = {xr - dx, b->sill_z}, rar[2] = {xr + dx, b->sill_z};
    double a0 = atan2(dz, -dx); /* front end angle (left, slightly down) */
    if (a0 < 0)
        a0 += 2 * M_PI;
    double sweep = atan2(dz, dx) - a0; /* negative: clockwise, over the wheel */
    path *B = &b->bottom;
    /* pins: Q(0), then per arch its front end, top and rear end, then Q(end) */
    const double *starts[2] = {q0, far_}, *ends[2] = {faf, raf};
    b->bottom_pin_s[0] = 0;
    for (int a = 0; a < 2; a++) {
        path_line(B, starts[a], ends[a]);
        b->bottom_pin_s[3 * a + 1] = B->total;
        path_arc(B, b->arch_c[a], b->arch_r, a0, 0.5 * sweep);
        b->bottom_pin_s[3 * a + 2] = B->total;
        path_arc(B, b->arch_c[a], b->arch_r, a0 + 0.5 * sweep, 0.5 * sweep);
        b->bottom_pin_s[3 * a + 3] = B->total;
    }
    path_line(B, rar, qe);
    b->bottom_pin_s[7] = B->total;
    b->arch_end_x[0][0] = faf[0];
    b->arch_end_x[0][1] = far_[0];
    b->arch_end_x[1][0] = raf[0];
    b->arch_end_x[1][1] = rar[0];
    return MC_OK;
}

mc_status mc_template_sedan_profile(const mc_sedan_params *params, double step_mm, double *xz, size_t cap,
                                    size_t *count, double *codes_xz)
{
    mc_sedan_params p0;
    memset(&p0, 0, sizeof p0);
    body b;
    mc_status st = build_body(params ? params : &p0, &b);
    if (st)
        return st;
    if (!(step_mm > 0))
        return MC_ERR_INVALID_ARG;
    size_t nt = (size_t)ceil(b.top.total / step_mm), nb = (size_t)ceil(b.bottom.total / step_mm);
    size_t n = nt + 1 + nb + 1;
    if (count)
        *count = n;
    if (xz) {
        if (cap < n)
            return MC_ERR_RANGE;
        size_t k = 0;
        for (size_t i = 0; i <= nt; i++, k++)
            path_eval(&b.top, b.top.total * (double)i / (double)nt, xz + 2 * k, NULL);
        for (size_t i = 0; i <= nb; i++, k++) /* bottom from the rear forward */
            path_eval(&b.bottom, b.bottom.total * (double)(nb - i) / (double)nb, xz + 2 * k, NULL);
    }
    if (codes_xz) {
        for (int i = 0; i < P_COUNT; i++)
            path_eval(&b.top, b.feat_s[i], codes_xz + 2 * i, NULL);
        static const int pin_of_code[6] = {2, 5, 1, 3, 4, 6};
        for (int i = 0; i < 6; i++)
            path_eval(&b.bottom, b.bottom_pin_s[pin_of_code[i]], codes_xz + 2 * (P_COUNT + i), NULL);
    }
    return MC_OK;
}

/* ---- meshing ---- */

typedef struct layout {
    double h;
    int seg_count[P_COUNT - 1]; /* s segments between profile features */
    int ns, nt, na, nf;         /* band: s segments, t segments, shoulder arc and flat segments */
    int ni, nj;                 /* side block */
    int k_hf, k_tail;
    int arch_top_i[2];          /* bottom node index of each arch top in its block */
} layout;

static int iround(double x) { return (int)floor(x + 0.5); }

static void plan(const body *b, double h, layout *L)
{
    memset(L, 0, sizeof *L);
    L->h = h;
    const double *fs = b->feat_s;
    /* the side block's two ends (nose face, tail face) need the same count */
    double lf = fs[P_HOOD_FRONT] - fs[P_FRONT_BOTTOM], lr = fs[P_REAR_BOTTOM] - fs[P_TAIL];
    /* rows: balance the aspect of the thinnest (over the arches) and tallest columns */
    double hmin = 1e30, hmax = 0;
    for (int k = 0; k <= 200; k++) {
        double s = fs[P_HOOD_FRONT] + (fs[P_TAIL] - fs[P_HOOD_FRONT]) * k / 200.0, q[2];
        eval_q(b, s, q);
        double zb = b->sill_z;
        for (int a = 0; a < 2; a++) {
            double dx = q[0] - b->arch_c[a][0];
            if (fabs(dx) < b->arch_r) {
                double za = b->arch_c[a][1] + sqrt(b->arch_r * b->arch_r - dx * dx);
                if (za > zb) zb = za;
            }
        }
        double hh = q[1] - zb;
        if (hh < hmin) hmin = hh;
        if (hh > hmax) hmax = hh;
    }
    double heff = sqrt(hmin * hmax);
    int nj = iround(heff / h);
    int nfc = iround(0.5 * (lf + lr) / (1.3 * h));
    if (nfc > nj) nj = nfc;
    if (nj < 4) nj = 4;
    L->nj = nj;
    L->seg_count[P_FRONT_BOTTOM] = 0; /* front face: split between the two segments below */
    double l01 = fs[P_NOSE] - fs[P_FRONT_BOTTOM];
    int c01 = iround(nj * l01 / lf);
    if (c01 < 1) c01 = 1;
    if (c01 > nj - 1) c01 = nj - 1;
    L->seg_count[0] = c01;
    L->seg_count[1] = nj - c01;
    for (int i = P_HOOD_FRONT; i < P_TAIL; i++) {
        int c = iround((fs[i + 1] - fs[i]) / h);
        L->seg_count[i] = c < 2 ? 2 : c;
    }
    L->seg_count[P_TAIL] = nj;
    L->ns = 0;
    for (int i = 0; i < P_COUNT - 1; i++)
        L->ns += L->seg_count[i];
    L->k_hf = L->seg_count[0] + L->seg_count[1];
    L->k_tail = L->ns - nj;
    L->ni = L->k_tail - L->k_hf;
    double r = b->r, w = b->p.width_mm;
    L->na = iround(M_PI * r / 2 / h);
    if (L->na < 2) L->na = 2;
    L->nf = iround((w - 2 * r) / h);
    if (L->nf < 2) L->nf = 2;
    L->nt = 2 * L->na + L->nf;
}

static size_t node_estimate(const layout *L)
{
    size_t band = (size_t)(L->ns + 1) * (size_t)(L->nt + 1);
    size_t side = (size_t)(L->ni - 1) * (size_t)L->nj; /* rows 0..nj-1, interior columns */
    return band + 2 * side;
}

/* arc length of band s-node k */
static double s_of(const body *b, const layout *L, int k)
{
    int seg = 0, base = 0;
    while (seg < P_COUNT - 2 && k > base + L->seg_count[seg]) {
        base += L->seg_count[seg];
        seg++;
    }
    double s0 = b->feat_s[seg], s1 = b->feat_s[seg + 1];
    return s0 + (s1 - s0) * (double)(k - base) / (double)L->seg_count[seg];
}

static int seg_of(const layout *L, int k) /* segment of the band strip k..k+1 */
{
    int seg = 0, base = 0;
    while (seg < P_COUNT - 2 && k >= base + L->seg_count[seg]) {
        base += L->seg_count[seg];
        seg++;
    }
    return seg;
}

/* Winslow smoothing of a structured grid (ni+1) x (nj+1), boundary fixed. */
static void winslow(double *X, int ni, int nj, int sweeps)
{
    int W = ni + 1;
#define PX(i, j) (X + 2 * ((size_t)(j) * (size_t)W + (size_t)(i)))
    for (int it = 0; it < sweeps; it++) {
        for (int j = 1; j < nj; j++)
            for (int i = 1; i < ni; i++) {
                double *c = PX(i, j);
                const double *e = PX(i + 1, j), *w = PX(i - 1, j), *n = PX(i, j + 1), *s = PX(i, j - 1);
                const double *ne = PX(i + 1, j + 1), *nw = PX(i - 1, j + 1), *se = PX(i + 1, j - 1),
                             *sw = PX(i - 1, j - 1);
                double xx = 0.5 * (e[0] - w[0]), xz = 0.5 * (e[1] - w[1]);
                double ex = 0.5 * (n[0] - s[0]), ez = 0.5 * (n[1] - s[1]);
                double al = ex * ex + ez * ez, be = xx * ex + xz * ez, ga = xx * xx + xz * xz;
                double den = 2 * (al + ga);
                if (den <= 0)
                    continue;
                for (int k = 0; k < 2; k++) {
                    double v = (al * (e[k] + w[k]) + ga * (n[k] + s[k]) - 0.5 * be * (ne[k] - se[k] - nw[k] + sw[k])) / den;
                    c[k] += 1.2 * (v - c[k]);
                }
            }
    }
#undef PX
}

/* Index of a quad corner over 150 deg, or -1. */
static int obtuse_corner(const double *xyz, const int64_t *q)
{
    for (int k = 0; k < 4; k++) {
        const double *p = xyz + 3 * q[k], *a = xyz + 3 * q[(k + 1) % 4], *c = xyz + 3 * q[(k + 3) % 4];
        double u[3] = {a[0] - p[0], a[1] - p[1], a[2] - p[2]}, v[3] = {c[0] - p[0], c[1] - p[1], c[2] - p[2]};
        double cu = (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) /
                    (sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
        if (cu < cos(150.0 * M_PI / 180.0))
            return k;
    }
    return -1;
}


/* Moves the inner node D of a corner quad (C, A, D, B; C near 180 deg, split into two
 * triangles through C and D) onto the corner's inner bisector at the mean length of CA
 * and CB, or the largest part of that move (1, 3/4, 1/2, 1/4) that keeps every element
 * around D (all among the side's, from element e0 on) at aspect <= 5 and corner angles
 * in [30, 150] deg. */
static void even_corner(mc_mesh *m, size_t e0, const int64_t q[4])
{
    const double *C = m->xyz + 3 * q[0], *A = m->xyz + 3 * q[1], *B = m->xyz + 3 * q[3];
    double *D = m->xyz + 3 * q[2];
    double ua[3], ub[3], la = 0, lb = 0, bs[3], lbs = 0, side = 0;
    for (int d = 0; d < 3; d++) {
        ua[d] = A[d] - C[d];
        ub[d] = B[d] - C[d];
        la += ua[d] * ua[d];
        lb += ub[d] * ub[d];
    }
    la = sqrt(la);
    lb = sqrt(lb);
    if (la <= 0 || lb <= 0)
        return;
    for (int d = 0; d < 3; d++) {
        bs[d] = ua[d] / la + ub[d] / lb;
        lbs += bs[d] * bs[d];
        side += bs[d] * (D[d] - C[d]);
    }
    lbs = sqrt(lbs);
    if (lbs < 1e-9)
        return;
    double old[3], target[3];
    for (int d = 0; d < 3; d++) {
        old[d] = D[d];
        target[d] = C[d] + (side < 0 ? -1 : 1) * 0.5 * (la + lb) * bs[d] / lbs;
    }
    size_t around[16], na = 0;
    for (size_t e = e0; e < m->elem_count && na < 16; e++)
        for (size_t k = m->elem_start[e]; k < m->elem_start[e + 1]; k++)
            if ((int64_t)m->conn[k] == q[2]) {
                around[na++] = e;
                break;
            }
    static const double part[4] = {1, 0.75, 0.5, 0.25};
    for (int t = 0; t < 4; t++) {
        for (int d = 0; d < 3; d++)
            D[d] = old[d] + part[t] * (target[d] - old[d]);
        int good = 1;
        for (size_t k = 0; k < na && good; k++) {
            mc_elem_quality eq;
            good = mc_quality_elem(m, around[k], &eq) == MC_OK && !eq.inverted && !eq.collapsed && eq.aspect <= 5 &&
                   eq.min_angle_deg >= 30 && eq.max_angle_deg <= 150;
        }
        if (good)
            return;
    }
    memcpy(D, old, sizeof old);
}

#ifndef MC_SEDAN_LEAN
#define MC_SEDAN_LEAN 0.3
#endif

/* part ids */
enum {
    PART_FRONT_BUMPER = 1, PART_HOOD, PART_WINDSHIELD, PART_ROOF, PART_BACKLIGHT, PART_DECK_LID, PART_REAR_BUMPER,
    PART_FRONT_FENDER, PART_FRONT_DOOR, PART_REAR_DOOR, PART_REAR_QUARTER, PART_GREENHOUSE, PART_WHEEL_FL,
    PART_WHEEL_FR, PART_WHEEL_RL, PART_WHEEL_RR
};
static const char *const part_names[] = {"", "front_bumper", "hood", "windshield", "roof", "backlight", "deck_lid",
                                         "rear_bumper", "front_fender", "front_door", "rear_door", "rear_quarter",
                                         "greenhouse", "wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"};

/* One wheel: an O-grid outer face (a q x q square in the middle, nr rings out to the
 * tyre radius, 4q nodes around) in the plane y = y_out, and the tread band from y_out
 * to y_in. Faces wound so their normals point away from the car. */
static int wheel_rings(int q) { return q < 2 ? 1 : 3 * q / 4; }
static int wheel_rows(int q) { return q < 4 ? 1 : 3 * q / 8; }

static mc_status add_wheel(mc_mesh *out, int Q, double xc, double zc, double r, double y_out, double y_in, int part,
                           int64_t *eid)
{
    const int NR = wheel_rings(Q), NA = 4 * Q, NW = wheel_rows(Q);
    enum { QM = 8, NRM = 6, NAM = 32, NWM = 3 };
    if (Q > QM)
        return MC_ERR_INVALID_ARG;
    size_t sq[QM + 1][QM + 1], ring[NRM + 1][NAM], tread[NWM + 1][NAM];
    const double a = 0.3 * r;
    mc_status st = MC_OK;
    for (int k = 0; k <= Q && !st; k++)
        for (int i = 0; i <= Q && !st; i++)
            st = mc_mesh_add_node(out, (int64_t)out->node_count + 1, xc - a + 2 * a * i / Q, y_out,
                                  zc - a + 2 * a * k / Q, &sq[k][i]);
    /* the square's boundary counter-clockwise in (x, z) from its corner at -45 deg */
    for (int j = 0; j < NA; j++) {
        int e = j / Q, t = j % Q;
        int i, k;
        switch (e) {
        case 0: i = Q; k = t; break;
        case 1: i = Q - t; k = Q; break;
        case 2: i = 0; k = Q - t; break;
        default: i = t; k = 0; break;
        }
        ring[0][j] = sq[k][i];
    }
    for (int l = 1; l <= NR && !st; l++)
        for (int j = 0; j < NA && !st; j++) {
            const double *S = out->xyz + 3 * ring[0][j];
            double th = -0.25 * M_PI + 2 * M_PI * j / NA, t = (double)l / NR;
            double x = (1 - t) * S[0] + t * (xc + r * cos(th)), z = (1 - t) * S[2] + t * (zc + r * sin(th));
            st = mc_mesh_add_node(out, (int64_t)out->node_count + 1, x, y_out, z, &ring[l][j]);
        }
    for (int j = 0; j < NA; j++)
        tread[0][j] = ring[NR][j];
    for (int w = 1; w <= NW && !st; w++)
        for (int j = 0; j < NA && !st; j++) {
            const double *C = out->xyz + 3 * ring[NR][j];
            st = mc_mesh_add_node(out, (int64_t)out->node_count + 1, C[0], y_out + (y_in - y_out) * w / NW, C[2],
                                  &tread[w][j]);
        }
    int flip = y_out > 0; /* counter-clockwise in (x, z) faces -y */
#define QUAD(A, B, C, D)                                                                                    \
    do {                                                                                                    \
        int64_t q_[4] = {(int64_t)(A), (int64_t)(flip ? (D) : (B)), (int64_t)(C), (int64_t)(flip ? (B) : (D))}; \
        if (!st)                                                                                            \
            st = mc_mesh_add_elem(out, (*eid)++, MC_ELEM_QUAD4, part, q_);                                  \
    } while (0)
    for (int k = 0; k < Q; k++)
        for (int i = 0; i < Q; i++)
            QUAD(sq[k][i], sq[k][i + 1], sq[k + 1][i + 1], sq[k + 1][i]);
    for (int l = 0; l < NR; l++)
        for (int j = 0; j < NA; j++)
            QUAD(ring[l][j], ring[l + 1][j], ring[l + 1][(j + 1) % NA], ring[l][(j + 1) % NA]);
    /* the tread: outward normals; y_in is nearer the centre plane than y_out */
    flip = !flip;
    for (int w = 0; w < NW; w++)
        for (int j = 0; j < NA; j++)
            QUAD(tread[w][j], tread[w][(j + 1) % NA], tread[w + 1][(j + 1) % NA], tread[w + 1][j]);
#undef QUAD
    return st;
}

mc_status mc_template_sedan(const mc_sedan_params *params, mc_mesh *out)
{
    mc_sedan_params p0;
    memset(&p0, 0, sizeof p0);
    body b;
    mc_status st = build_body(params ? params : &p0, &b);
    if (st)
        return st;
    /* the wheels' share of the node target, then the body's element size: N ~ 1/h^2 */
    int wq = b.p.target_nodes >= 50000 ? 8 : b.p.target_nodes >= 10000 ? 4 : 2;
    size_t wheel_nodes = b.p.open_arches ? 0 : 4 * (size_t)((wq + 1) * (wq + 1) + 4 * wq * (wheel_rings(wq) + wheel_rows(wq)));
    double body_target = (double)b.p.target_nodes - (double)wheel_nodes;
    double area = 2 * b.p.length_mm * b.p.height_mm * 0.55 + b.top.total * b.p.width_mm;
    double h = sqrt(area / body_target);
    layout L;
    for (int it = 0; it < 4; it++) {
        plan(&b, h, &L);
        h *= sqrt((double)node_estimate(&L) / body_target);
    }
    plan(&b, h, &L);
    if (L.ni < 20)
        return MC_ERR_RANGE;
    out->frame.unit_m = 0.001;
    out->frame.up_axis = 2;
    const double W2 = 0.5 * b.p.width_mm, r = b.r;
    /* band nodes */
    size_t nt1 = (size_t)L.nt + 1;
    for (int k = 0; k <= L.ns; k++) {
        double s = s_of(&b, &L, k), pt[2], tg[2];
        path_eval(&b.top, s, pt, tg);
        double n[2] = {-tg[1], tg[0]};
        for (int t = 0; t <= L.nt; t++) {
            double x, y, z;
            if (t < L.na || t > L.na + L.nf) {
                int left = t < L.na;
                double phi = left ? (M_PI / 2) * (double)(L.na - t) / L.na : (M_PI / 2) * (double)(t - L.na - L.nf) / L.na;
                double sy = left ? -1 : 1;
                double cx = pt[0] - r * n[0], cz = pt[1] - r * n[1], cy = sy * (W2 - r);
                x = cx + r * cos(phi) * n[0];
                z = cz + r * cos(phi) * n[1];
                y = cy + sy * r * sin(phi);
            } else {
                x = pt[0];
                z = pt[1];
                y = -(W2 - r) + 2 * (W2 - r) * (double)(t - L.na) / L.nf;
            }
            if ((st = mc_mesh_add_node(out, (int64_t)out->node_count + 1, x, y, z, NULL))) {
                mc_mesh_free(out);
                return st;
            }
        }
    }
    /* The sides: five structured blocks per side, split by cut curves that leave
     * each arch end along the bisector of its corner (so every block corner there is
     * near half of the corner's 104 deg) and rise to the side's upper edge Q. Block
     * 0 is the front overhang, 1 the front arch, 2 the doors, 3 the rear arch, 4 the
     * rear overhang; the arches are the bottoms of blocks 1 and 3. */
    const int nj = L.nj;
    static const int cut_pin[4] = {1, 3, 4, 6}; /* FAF, FAR, RAF, RAR in bottom_pin_s */
    double corner[4][2], bis[4][2];
    int kc[6];
    kc[0] = L.k_hf;
    kc[5] = L.k_tail;
    for (int c = 0; c < 4; c++) {
        double sp = b.bottom_pin_s[cut_pin[c]], t1[2], t2[2], tmp[2];
        path_eval(&b.bottom, sp, corner[c], NULL);
        path_eval(&b.bottom, sp - 1e-6, tmp, t1);
        path_eval(&b.bottom, sp + 1e-6, tmp, t2);
        double bx = -t1[0] + t2[0], bz = -t1[1] + t2[1], bl = hypot(bx, bz);
        bis[c][0] = bx / bl;
        bis[c][1] = bz / bl;
        /* the cut reaches Q a fraction of the way to where the bisector ray would */
        int knear = L.k_hf;
        double best = 1e300, q[2];
        for (int k = L.k_hf; k <= L.k_tail; k++) {
            eval_q(&b, s_of(&b, &L, k), q);
            if (fabs(q[0] - corner[c][0]) < best) {
                best = fabs(q[0] - corner[c][0]);
                knear = k;
            }
        }
        eval_q(&b, s_of(&b, &L, knear), q);
        double xt = corner[c][0] + MC_SEDAN_LEAN * bis[c][0] / bis[c][1] * (q[1] - corner[c][1]);
        best = 1e300;
        kc[c + 1] = knear;
        for (int k = L.k_hf; k <= L.k_tail; k++) {
            eval_q(&b, s_of(&b, &L, k), q);
            if (fabs(q[0] - xt) < best) {
                best = fabs(q[0] - xt);
                kc[c + 1] = k;
            }
        }
    }
    for (int c = 1; c < 6; c++)
        if (kc[c] < kc[c - 1] + 3) {
            mc_mesh_free(out);
            return MC_ERR_RANGE;
        }
    /* cut nodes, uniform in arc length along a cubic from the corner (leaving along
     * the bisector) to Q (arriving vertically) */
    double *cut = malloc(sizeof *cut * 2 * 4 * (size_t)(nj + 1));
    if (!cut) {
        mc_mesh_free(out);
        return MC_ERR_NOMEM;
    }
#define CUT(c, j) (cut + 2 * ((size_t)(c) * (size_t)(nj + 1) + (size_t)(j)))
    for (int c = 0; c < 4; c++) {
        double P0[2] = {corner[c][0], corner[c][1]}, P3[2];
        eval_q(&b, s_of(&b, &L, kc[c + 1]), P3);
        double d = 0.45 * hypot(P3[0] - P0[0], P3[1] - P0[1]);
        double P1[2] = {P0[0] + d * bis[c][0], P0[1] + d * bis[c][1]}, P2[2] = {P3[0], P3[1] - d};
        enum { NS = 1024 };
        double len[NS + 1], pts[NS + 1][2];
        len[0] = 0;
        for (int k = 0; k <= NS; k++) {
            double t = (double)k / NS, u = 1 - t;
            for (int e = 0; e < 2; e++)
                pts[k][e] = u * u * u * P0[e] + 3 * u * u * t * P1[e] + 3 * u * t * t * P2[e] + t * t * t * P3[e];
            if (k)
                len[k] = len[k - 1] + hypot(pts[k][0] - pts[k - 1][0], pts[k][1] - pts[k - 1][1]);
        }
        int k = 0;
        for (int j = 0; j <= nj; j++) {
            double target = len[NS] * j / nj;
            while (k < NS - 1 && len[k + 1] < target)
                k++;
            double f = len[k + 1] > len[k] ? (target - len[k]) / (len[k + 1] - len[k]) : 0;
            if (f > 1)
                f = 1;
            CUT(c, j)[0] = pts[k][0] + f * (pts[k + 1][0] - pts[k][0]);
            CUT(c, j)[1] = pts[k][1] + f * (pts[k + 1][1] - pts[k][1]);
        }
        memcpy(CUT(c, 0), P0, sizeof P0);
        memcpy(CUT(c, nj), P3, sizeof P3);
    }
    /* block grids in (x, z) */
    enum { NB = 5 };
    double *X[NB] = {0};
    int bni[NB];
    double bs0[NB], bs1[NB];
    for (int k = 0; k < NB; k++) {
        bni[k] = kc[k + 1] - kc[k];
        bs0[k] = k == 0 ? 0 : b.bottom_pin_s[cut_pin[k - 1]];
        bs1[k] = k == NB - 1 ? b.bottom.total : b.bottom_pin_s[cut_pin[k]];
    }
    double *sb = NULL;
    for (int k = 0; k < NB && !st; k++) {
        int ni = bni[k], Wd = ni + 1;
        X[k] = malloc(sizeof(double) * 2 * (size_t)Wd * (size_t)(nj + 1));
        free(sb);
        sb = malloc(sizeof *sb * (size_t)Wd);
        if (!X[k] || !sb) {
            st = MC_ERR_NOMEM;
            break;
        }
        double *G = X[k];
#define PX(i, j) (G + 2 * ((size_t)(j) * (size_t)Wd + (size_t)(i)))
        for (int i = 0; i <= ni; i++)
            eval_q(&b, s_of(&b, &L, kc[k] + i), PX(i, nj));
        for (int j = 0; j < nj; j++) {
            if (k == 0)
                eval_q(&b, s_of(&b, &L, j), PX(0, j));
            else
                memcpy(PX(0, j), CUT(k - 1, j), 2 * sizeof(double));
            if (k == NB - 1)
                eval_q(&b, s_of(&b, &L, L.ns - j), PX(ni, j));
            else
                memcpy(PX(ni, j), CUT(k, j), 2 * sizeof(double));
        }
        for (int i = 0; i <= ni; i++) {
            sb[i] = bs0[k] + (bs1[k] - bs0[k]) * (double)i / ni;
            if (i > 0 && i < ni)
                path_eval(&b.bottom, sb[i], PX(i, 0), NULL);
        }
        for (int j = 1; j < nj; j++)
            for (int i = 1; i < ni; i++) {
                double xi = (double)i / ni, et = (double)j / nj;
                for (int e = 0; e < 2; e++)
                    PX(i, j)[e] = (1 - et) * PX(i, 0)[e] + et * PX(i, nj)[e] + (1 - xi) * PX(0, j)[e] +
                                  xi * PX(ni, j)[e] -
                                  ((1 - xi) * (1 - et) * PX(0, 0)[e] + xi * (1 - et) * PX(ni, 0)[e] +
                                   (1 - xi) * et * PX(0, nj)[e] + xi * et * PX(ni, nj)[e]);
            }
        /* Winslow sweeps; between them the bottom nodes slide along B towards the foot
         * of their column's second node (columns meet the arches at right angles),
         * blended with even spacing */
        int sweeps = 300 + 2 * (ni > nj ? ni : nj);
        for (int pass = 0; pass < sweeps / 10; pass++) {
            winslow(G, ni, nj, 10);
            for (int i = 1; i < ni; i++) {
                double lo = sb[i - 1], hi = sb[i + 1], best = sb[i], bd = 1e300;
                const double *t = PX(i, 1);
                for (int q = 0; q <= 24; q++) {
                    double s = lo + (hi - lo) * (0.02 + 0.96 * q / 24.0), pt[2];
                    path_eval(&b.bottom, s, pt, NULL);
                    double dd = (pt[0] - t[0]) * (pt[0] - t[0]) + (pt[1] - t[1]) * (pt[1] - t[1]);
                    if (dd < bd) {
                        bd = dd;
                        best = s;
                    }
                }
                sb[i] = 0.5 * sb[i] + 0.5 * (0.5 * best + 0.25 * (sb[i - 1] + sb[i + 1]));
                path_eval(&b.bottom, sb[i], PX(i, 0), NULL);
            }
        }
        winslow(G, ni, nj, 20);
        /* arch tops: the bottom node nearest each is its feature node */
        if (k == 1 || k == 3) {
            double sa = b.bottom_pin_s[k == 1 ? 2 : 5], bd = 1e300;
            int bi = 1;
            for (int i = 1; i < ni; i++)
                if (fabs(sb[i] - sa) < bd) {
                    bd = fabs(sb[i] - sa);
                    bi = i;
                }
            L.arch_top_i[k == 1 ? 0 : 1] = bi;
        }
#undef PX
    }
    free(sb);
    /* nodes of both sides; the band's edge nodes are shared */
    size_t *cut_id[2] = {0}, *bid[2][NB] = {{0}};
    for (int side = 0; side < 2 && !st; side++) {
        size_t tcol = side == 0 ? 0 : (size_t)L.nt;
        double y = side == 0 ? -W2 : W2;
        cut_id[side] = malloc(sizeof(size_t) * 4 * (size_t)(nj + 1));
        if (!cut_id[side]) {
            st = MC_ERR_NOMEM;
            break;
        }
        for (int c = 0; c < 4 && !st; c++)
            for (int j = 0; j <= nj && !st; j++) {
                size_t *slot = &cut_id[side][(size_t)c * (size_t)(nj + 1) + (size_t)j];
                if (j == nj)
                    *slot = (size_t)kc[c + 1] * nt1 + tcol;
                else
                    st = mc_mesh_add_node(out, (int64_t)out->node_count + 1, CUT(c, j)[0], y, CUT(c, j)[1], slot);
            }
        for (int k = 0; k < NB && !st; k++) {
            int ni = bni[k], Wd = ni + 1;
            const double *G = X[k];
            bid[side][k] = malloc(sizeof(size_t) * (size_t)Wd * (size_t)(nj + 1));
            if (!bid[side][k]) {
                st = MC_ERR_NOMEM;
                break;
            }
            for (int j = 0; j <= nj && !st; j++)
                for (int i = 0; i <= ni && !st; i++) {
                    size_t *slot = &bid[side][k][(size_t)j * (size_t)Wd + (size_t)i];
                    if (j == nj)
                        *slot = (size_t)(kc[k] + i) * nt1 + tcol;
                    else if (i == 0)
                        *slot = k == 0 ? (size_t)j * nt1 + tcol : cut_id[side][(size_t)(k - 1) * (size_t)(nj + 1) + (size_t)j];
                    else if (i == ni)
                        *slot = k == NB - 1 ? (size_t)(L.ns - j) * nt1 + tcol
                                            : cut_id[side][(size_t)k * (size_t)(nj + 1) + (size_t)j];
                    else {
                        const double *pt = G + 2 * ((size_t)j * (size_t)Wd + (size_t)i);
                        st = mc_mesh_add_node(out, (int64_t)out->node_count + 1, pt[0], y, pt[1], slot);
                    }
                }
        }
    }
    /* parts */
    for (int pidx = 1; pidx <= PART_GREENHOUSE && !st; pidx++)
        st = mc_mesh_add_part(out, pidx, part_names[pidx]);
    static const int band_part[P_COUNT - 1] = {PART_FRONT_BUMPER, PART_FRONT_BUMPER, PART_HOOD, PART_WINDSHIELD,
                                               PART_ROOF, PART_BACKLIGHT, PART_DECK_LID, PART_REAR_BUMPER};
    int64_t eid = 1;
    int64_t corner_q[16][4]; /* split corners: C, A, D, B (C the obtuse one) */
    int ncorner = 0;
    for (int k = 0; k < L.ns && !st; k++) {
        int part = band_part[seg_of(&L, k)];
        for (int t = 0; t < L.nt && !st; t++) {
            int64_t q[4] = {(int64_t)((size_t)k * nt1 + t), (int64_t)((size_t)(k + 1) * nt1 + t),
                            (int64_t)((size_t)(k + 1) * nt1 + t + 1), (int64_t)((size_t)k * nt1 + t + 1)};
            st = mc_mesh_add_elem(out, eid++, MC_ELEM_QUAD4, part, q);
        }
    }
    /* side parts: split by x at the door lines; greenhouse above the belt line */
    const size_t side_e0 = out->elem_count;
    double qws[2], qdk[2];
    eval_q(&b, b.feat_s[P_WS_BASE], qws);
    eval_q(&b, b.feat_s[P_DECK], qdk);
    double x_fb = b.arch_end_x[0][0] - 40, x_a = qws[0] - 60, x_b = 0.5 * (qws[0] + qdk[0]) + 80,
           x_c = b.arch_end_x[1][0] + 30, x_rb = b.arch_end_x[1][1] + 40;
    for (int side = 0; side < 2 && !st; side++)
        for (int k = 0; k < NB && !st; k++) {
            int ni = bni[k], Wd = ni + 1;
            const size_t *id = bid[side][k];
            for (int j = 0; j < nj && !st; j++)
                for (int i = 0; i < ni && !st; i++) {
                    size_t a = id[(size_t)j * Wd + i], bb = id[(size_t)j * Wd + i + 1],
                           c = id[(size_t)(j + 1) * Wd + i + 1], d = id[(size_t)(j + 1) * Wd + i];
                    double cx = 0.25 * (out->xyz[3 * a] + out->xyz[3 * bb] + out->xyz[3 * c] + out->xyz[3 * d]);
                    double cz =
                        0.25 * (out->xyz[3 * a + 2] + out->xyz[3 * bb + 2] + out->xyz[3 * c + 2] + out->xyz[3 * d + 2]);
                    double u = (cx - qws[0]) / (qdk[0] - qws[0]);
                    double belt = qws[1] + u * (qdk[1] - qws[1]);
                    int part;
                    if (cx > qws[0] && cx < qdk[0] && cz > belt)
                        part = PART_GREENHOUSE;
                    else if (cx < x_fb)
                        part = PART_FRONT_BUMPER;
                    else if (cx < x_a)
                        part = PART_FRONT_FENDER;
                    else if (cx < x_b)
                        part = PART_FRONT_DOOR;
                    else if (cx < x_c)
                        part = PART_REAR_DOOR;
                    else if (cx < x_rb)
                        part = PART_REAR_QUARTER;
                    else
                        part = PART_REAR_BUMPER;
                    int64_t q[4];
                    if (side == 0) {
                        q[0] = (int64_t)a; q[1] = (int64_t)bb; q[2] = (int64_t)c; q[3] = (int64_t)d;
                    } else {
                        q[0] = (int64_t)a; q[1] = (int64_t)d; q[2] = (int64_t)c; q[3] = (int64_t)bb;
                    }
                    /* a block corner on a smooth stretch of the profile leaves one quad with
                     * a corner near 180 deg: two triangles through that corner instead */
                    int ko = obtuse_corner(out->xyz, q);
                    if (ko >= 0) {
                        if (ncorner < (int)(sizeof corner_q / sizeof corner_q[0]))
                            for (int d = 0; d < 4; d++)
                                corner_q[ncorner][d] = q[(ko + d) % 4];
                        ncorner++;
                        int64_t t1[3] = {q[ko], q[(ko + 1) % 4], q[(ko + 2) % 4]};
                        int64_t t2[3] = {q[ko], q[(ko + 2) % 4], q[(ko + 3) % 4]};
                        st = mc_mesh_add_elem(out, eid++, MC_ELEM_TRIA3, part, t1);
                        if (!st)
                            st = mc_mesh_add_elem(out, eid++, MC_ELEM_TRIA3, part, t2);
                    } else {
                        st = mc_mesh_add_elem(out, eid++, MC_ELEM_QUAD4, part, q);
                    }
                }
        }
    /* Each split corner's inner node goes onto the corner's bisector, as far in as the
     * corner's two edges are long: two even triangles (apex near half the corner) that a
     * morph squeezing the corner does not flatten first. The whole move, or a part of
     * it, only where every element around the node stays within the CAE floor. */
    for (int k = 0; k < ncorner && k < (int)(sizeof corner_q / sizeof corner_q[0]) && !st; k++)
        even_corner(out, side_e0, corner_q[k]);
    /* feature codes as node sets */
    size_t *tmp = st ? NULL : malloc(sizeof(size_t) * (nt1 + 4));
    if (!tmp && !st)
        st = MC_ERR_NOMEM;
    int kf[P_COUNT] = {0, L.seg_count[0], L.k_hf, 0, 0, 0, 0, L.k_tail, L.ns};
    {
        int base = L.k_hf;
        for (int i = P_HOOD_FRONT; i < P_TAIL; i++) {
            kf[i] = base;
            base += L.seg_count[i];
        }
    }
    for (int f = 0; f < P_COUNT && !st; f++) {
        size_t n = 0;
        for (int t = L.na; t <= L.na + L.nf; t++)
            tmp[n++] = (size_t)kf[f] * nt1 + (size_t)t;
        st = mc_mesh_add_set(out, f + 1, mc_sedan_codes[f], tmp, n);
    }
    /* front_arch, rear_arch (tops), then the arch ends (the cuts' first nodes) */
    for (int c = 0; c < 6 && !st; c++) {
        for (int side = 0; side < 2; side++) {
            if (c < 2) {
                int k = c == 0 ? 1 : 3;
                tmp[side] = bid[side][k][(size_t)L.arch_top_i[c]];
            } else {
                tmp[side] = cut_id[side][(size_t)(c - 2) * (size_t)(nj + 1)];
            }
        }
        st = mc_mesh_add_set(out, P_COUNT + c + 1, mc_sedan_codes[P_COUNT + c], tmp, 2);
    }
    /* wheels: standing on the ground in the arches, the tyre's top just under the arch's,
     * the outer face inset from the side; in side view the tyre and the arch overlap
     * where the cut-out is open below the sill */
    if (!st && !b.p.open_arches) {
        double rt = 0.5 * (b.arch_c[0][1] + b.arch_r) - 5;
        double tw = 0.12 * b.p.width_mm, yo = W2 - 0.025 * b.p.width_mm;
        for (int w = 0; w < 4 && !st; w++) {
            int front = w < 2, left = (w % 2) == 0; /* vehicle left is -y */
            st = mc_mesh_add_part(out, PART_WHEEL_FL + w, part_names[PART_WHEEL_FL + w]);
            if (!st)
                st = add_wheel(out, wq, b.arch_c[front ? 0 : 1][0], rt, rt, left ? -yo : yo, left ? -(yo - tw) : yo - tw,
                               PART_WHEEL_FL + w, &eid);
        }
    }
    free(tmp);
    free(cut);
    for (int k = 0; k < NB; k++) {
        free(X[k]);
        free(bid[0][k]);
        free(bid[1][k]);
    }
    free(cut_id[0]);
    free(cut_id[1]);
#undef CUT
    if (st)
        mc_mesh_free(out);
    return st;
}
