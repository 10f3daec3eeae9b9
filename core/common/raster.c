/* Cell-edge boundary tracing (a square-tracing variant that follows cracks between
 * cells, 8-connected object). Depends on raster.h. */
#include "raster.h"

size_t mc_raster_trace(const unsigned char *cells, int w, int h, int *corners, size_t cap)
{
    size_t start = (size_t)-1;
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++)
        if (cells[i]) {
            start = i;
            break;
        }
    if (start == (size_t)-1)
        return 0;
#define IN(i, j) ((i) >= 0 && (j) >= 0 && (i) < w && (j) < h && cells[(size_t)(j) * (size_t)w + (size_t)(i)])
    /* from the first cell's corner heading +i: the cell is on the left (j + 1 side) */
    int si = (int)(start % (size_t)w), sj = (int)(start / (size_t)w);
    int ci = si, cj = sj, d = 0; /* 0 +i, 1 +j, 2 -i, 3 -j */
    const int DI[4] = {1, 0, -1, 0}, DJ[4] = {0, 1, 0, -1};
    size_t n = 0, guard = 4 * (size_t)w * (size_t)h + 8;
    do {
        if (corners && n < cap) {
            corners[2 * n] = ci;
            corners[2 * n + 1] = cj;
        }
        n++;
        ci += DI[d];
        cj += DJ[d];
        /* the cells ahead of corner (ci, cj): on the left and on the right of heading d */
        int al_i, al_j, ar_i, ar_j;
        switch (d) {
        case 0: al_i = ci; al_j = cj; ar_i = ci; ar_j = cj - 1; break;
        case 1: al_i = ci - 1; al_j = cj; ar_i = ci; ar_j = cj; break;
        case 2: al_i = ci - 1; al_j = cj - 1; ar_i = ci - 1; ar_j = cj; break;
        default: al_i = ci; al_j = cj - 1; ar_i = ci - 1; ar_j = cj - 1; break;
        }
        if (IN(ar_i, ar_j))
            d = (d + 3) % 4; /* the object goes on to the right: turn right */
        else if (!IN(al_i, al_j))
            d = (d + 1) % 4; /* it ends ahead: turn left round it */
    } while ((ci != si || cj != sj || d != 0) && --guard);
#undef IN
    return n;
}
