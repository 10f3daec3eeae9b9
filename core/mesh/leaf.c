/* The built-in leaf: a blade outline (base to tip along x) meshed in strips between
 * columns of nodes, each strip triangulated by the shorter diagonal, cupped slightly
 * in z. Depends on mc/templates.h and libm. */
#include "mc/templates.h"

#include <math.h>
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include <stdlib.h>
#include <string.h>

/* half width at u in [0, 1] along the blade: ovate with an acuminate tip */
static double half_width(double u, double w)
{
    if (u <= 0 || u >= 1)
        return 0;
    return 0.5 * w * 1.3 * pow(sin(M_PI * pow(u, 0.75)), 0.85) * (1 - 0.25 * u);
}

mc_status mc_template_leaf(const mc_leaf_params *params, mc_mesh *out)
{
    mc_leaf_params p;
    memset(&p, 0, sizeof p);
    if (params)
        p = *params;
    if (p.length_mm <= 0) p.length_mm = 120;
    if (p.width_mm <= 0) p.width_mm = 60;
    if (p.target_nodes == 0) p.target_nodes = 20000;
    if (p.target_nodes < 100 || p.target_nodes > 20000000 || p.width_mm > 4 * p.length_mm)
        return MC_ERR_RANGE;
    double L = p.length_mm, W = p.width_mm;
    double area = 0;
    for (int k = 0; k < 1000; k++)
        area += 2 * half_width((k + 0.5) / 1000, W) * L / 1000;
    double h = sqrt(area / (double)p.target_nodes * 2 / sqrt(3.0));
    int nc = (int)ceil(L / h);
    if (nc < 4)
        nc = 4;
    out->frame.unit_m = 0.001;
    out->frame.up_axis = 2;
    size_t *start = malloc(sizeof *start * (size_t)(nc + 2));
    int *cnt = malloc(sizeof *cnt * (size_t)(nc + 1));
    if (!start || !cnt) {
        free(start);
        free(cnt);
        return MC_ERR_NOMEM;
    }
    mc_status st = MC_OK;
    for (int c = 0; c <= nc && !st; c++) {
        double u = (double)c / nc, x = u * L, hw = half_width(u, W);
        int n = (int)floor(2 * hw / (h * sqrt(3.0) / 2 * 1.15) + 0.5);
        if (c == 0 || c == nc)
            n = 0;
        else if (n < 1)
            n = 1;
        cnt[c] = n;
        start[c] = out->node_count;
        for (int k = 0; k <= n && !st; k++) {
            double y = n ? -hw + 2 * hw * k / n : 0;
            /* cupped: edges a little up, midrib along x slightly arched */
            double z = 0.08 * W * (y / (0.5 * W)) * (y / (0.5 * W)) + 0.03 * L * sin(M_PI * u);
            st = mc_mesh_add_node(out, (int64_t)out->node_count + 1, x, y, z, NULL);
        }
    }
    start[nc + 1] = out->node_count;
    if (!st)
        st = mc_mesh_add_part(out, 1, "blade");
    int64_t eid = 1;
    for (int c = 0; c < nc && !st; c++) {
        int a = 0, b = 0, na = cnt[c], nb = cnt[c + 1];
        while ((a < na || b < nb) && !st) {
            size_t A = start[c] + (size_t)a, B = start[c + 1] + (size_t)b;
            int adv_a;
            if (a == na)
                adv_a = 0;
            else if (b == nb)
                adv_a = 1;
            else {
                /* shorter diagonal: A+1 to B versus A to B+1 */
                const double *pa1 = out->xyz + 3 * (A + 1), *pb = out->xyz + 3 * B;
                const double *pa = out->xyz + 3 * A, *pb1 = out->xyz + 3 * (B + 1);
                double d1 = hypot(pa1[0] - pb[0], pa1[1] - pb[1]), d2 = hypot(pa[0] - pb1[0], pa[1] - pb1[1]);
                adv_a = d1 < d2;
            }
            int64_t t[3];
            if (adv_a) {
                t[0] = (int64_t)A; t[1] = (int64_t)B; t[2] = (int64_t)(A + 1);
                a++;
            } else {
                t[0] = (int64_t)A; t[1] = (int64_t)B; t[2] = (int64_t)(B + 1);
                b++;
            }
            st = mc_mesh_add_elem(out, eid++, MC_ELEM_TRIA3, 1, t);
        }
    }
    if (!st) {
        size_t base = start[0], tip = start[nc];
        st = mc_mesh_add_set(out, 1, "base", &base, 1);
        if (!st)
            st = mc_mesh_add_set(out, 2, "tip", &tip, 1);
    }
    free(start);
    free(cnt);
    if (st)
        mc_mesh_free(out);
    return st;
}
