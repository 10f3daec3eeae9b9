/* Frame to contour on generated studio frames with exact ground truth (1280 x 720,
 * blur 0.7 px, noise 0.8 %, JPEG 90): the floor (mean < 0.5 px, 95th
 * percentile < 1 px, max < 3 px) on clay, grey and dark bodies of four styles for
 * several seeds, and on leaves (a green blade, plan view), without and with a soft
 * shadow under the body and a specular band across it. With both, a grey body whose
 * band meets its outline at the backdrop's own brightness meets the whole floor on the
 * 24 frames of grey_band_seeds, on the soft_shadow ones and on 40 more (seeds 300-309,
 * GREY_BAND_MAX_PX, GREY_BAND_MET), but not yet for every seed. The sliver that the
 * band takes out of the mask along a deck or a hood is found by its chroma
 * (the body's tint, where its brightness is the backdrop's), and a thinner one by the
 * frame's outermost departure from the backdrop (thin_sliver); a band that runs out
 * through the outline leaves a slit in the mask, filled (band_slit). Where the sliver
 * differs from the backdrop by 1-3/255 in every channel, the contour keeps to the band's
 * edge, up to 10 px inside (seed 310; `contour_seeds 300 40 grey`: 7 of 320 frames past
 * 3 px, recorded in the issue note, not hidden here). Every
 * contour is a simple polygon (no knot). A thin antenna is in the contour unless a
 * minimum width cuts it off. Bad frames: blank, noise only, an object
 * touching the border, a cut-out with alpha. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "../../common_studio.h"

/* the grey body's band where it runs along the outline, seeds 300-309: every frame
 * meets the 3 px floor; seed 310's sedan and coupe do not (10.3 and 7.1 px, 10.3 and 9.1
 * before the outer step: their sliver has neither the body's brightness nor its tint) */
#define GREY_BAND_MAX_PX 3.0
#define GREY_BAND_MET 40

static const char *const style_name[5] = {"sedan", "hatchback", "SUV", "coupe", "leaf"};
static const char *const colour_name[3] = {"clay", "grey", "dark"};

/* pairs of segments of the closed contour that cross (a knot): 0 for a simple outline */
static size_t crossings(const double *xy, size_t n)
{
    size_t c = 0;
    for (size_t i = 0; i < n; i++) {
        const double *a = xy + 2 * i, *b = xy + 2 * ((i + 1) % n);
        for (size_t j = i + 2; j < n; j++) {
            if (i == 0 && j == n - 1)
                continue; /* neighbours across the seam */
            const double *p = xy + 2 * j, *q = xy + 2 * ((j + 1) % n);
            double d = (b[0] - a[0]) * (q[1] - p[1]) - (b[1] - a[1]) * (q[0] - p[0]);
            if (d == 0)
                continue;
            double t = ((p[0] - a[0]) * (q[1] - p[1]) - (p[1] - a[1]) * (q[0] - p[0])) / d;
            double u = ((p[0] - a[0]) * (b[1] - a[1]) - (p[1] - a[1]) * (b[0] - a[0])) / d;
            c += t > 0 && t < 1 && u > 0 && u < 1;
        }
    }
    return c;
}

/* the longest step from a point of the closed contour to the next: the contour is one
 * point about every spacing_px (1 px by default) of its length, so 2 px at most (before,
 * the points an excursion's drop took away left steps of up to 11 px: coupe 700's tail,
 * and 8.4 px on coupe 1247's, held in band_excursions) */
static double largest_step(const double *xy, size_t n)
{
    double s = 0;
    for (size_t i = 0; i < n; i++) {
        const size_t j = (i + 1) % n;
        s = fmax(s, hypot(xy[2 * j] - xy[2 * i], xy[2 * j + 1] - xy[2 * i + 1]));
    }
    return s;
}

static studio_score run_frame(int style, int colour, unsigned seed, int shadow, int specular, int *ok)
{
    studio p = {1280, 720, style, colour, seed, shadow, specular, 90, 0.008, 0.7, 0, 0, 0};
    studio_frame f;
    studio_score sc = {1e9, 1e9, 1e9};
    *ok = studio_render(&p, &f);
    if (!*ok)
        return sc;
    mc_plane ch[3];
    studio_planes(&f, 1280, 720, ch);
    mc_contour_result r;
    mc_status st = mc_contour_find(ch, 3, NULL, NULL, NULL, &r);
    if (st) {
        *ok = 0;
        studio_free(&f);
        return sc;
    }
    sc = studio_compare(&f, r.xy, r.count);
    size_t knots = crossings(r.xy, r.count);
    if (knots)
        print_message("  the contour crosses itself %zu times\n", knots);
    assert_int_equal(knots, 0);
    assert_true(largest_step(r.xy, r.count) <= 2.0);
    print_message("%-9s %-4s seed %3u%s%s: mean %.3f px, p95 %.3f px, max %.3f px (%zu points)\n", style_name[style],
                  style == 4 ? "green" : colour_name[colour], seed, shadow ? " shadow" : "", specular ? " specular" : "",
                  sc.mean, sc.p95, sc.max, r.count);
    mc_contour_result_free(&r);
    studio_free(&f);
    return sc;
}

static studio_score run(int style, int colour, unsigned seed, int *ok)
{
    return run_frame(style, colour, seed, 0, 0, ok);
}

static void specular_band(void **state)
{
    (void)state;
    /* a highlight band across the body: clay and dark bodies hold the floor. A grey body
     * whose band matches the backdrop does not yet, for every seed (the issue stays open
     * on it), so it is not claimed here. */
    for (int style = 0; style < 4; style++)
        for (int colour = 0; colour < 3; colour += 2)
            for (unsigned seed = 0; seed < 2; seed++) {
                int ok;
                studio_score sc = run_frame(style, colour, 30u + seed * 11 + (unsigned)(3 * style + colour), 0, 1, &ok);
                assert_true(ok);
                assert_true(sc.mean < 0.5);
                assert_true(sc.p95 < 1.0);
                assert_true(sc.max < 3.0);
            }
}

/* A dark, sharp contact shadow on the floor from tyre to tyre (as under a real car in a
 * studio): it joins the tyres along the ground and encloses the light gap under the body,
 * which a hole fill would close into the object (mean 10-16 px, max 48-80 px, before).
 * The floor's strip is taken out, the gap left open, and under each tyre the strip's rows
 * are cut to the tyre's circle (fitted to its flanks above the strip), their edges kept
 * from the GVF and the polish; at full resolution the tyre's foot in the strip is the arc
 * of a circle fitted to the contour on its lower flanks (before it, a point or two where
 * the strip's end met the tyre were 4-7 px off). The whole floor holds on 36 frames
 * (seeds 400-411 and 420-443), and on a grey coupe's notch at its band's end. */
/* one frame with shadow and band (and a contact shadow if asked), scored and printed,
 * the floor asserted; returns the max, and *slit, *departed and *chroma (may be NULL) get
 * the contour's counts, *outer (may be NULL) whether the outer reading won */
static double scored_case(int style, int colour, unsigned seed, int contact, size_t *slit, size_t *departed,
                          size_t *chroma, int *outer)
{
    studio p = {1280, 720, style, colour, seed, 1, 1, 90, 0.008, 0.7, 0, 0, contact};
    studio_frame f;
    assert_true(studio_render(&p, &f));
    mc_plane ch[3];
    studio_planes(&f, 1280, 720, ch);
    mc_contour_result r;
    assert_int_equal(mc_contour_find(ch, 3, NULL, NULL, NULL, &r), MC_OK);
    studio_score sc = studio_compare(&f, r.xy, r.count);
    print_message("%-9s %-4s seed %u%s: mean %.3f p95 %.3f max %.2f px, slit %zu px, %zu points moved out, %zu onto a "
                  "band's chroma, %zu back in onto the body's tint%s\n",
                  style_name[style], colour_name[colour], seed, contact ? " with a contact shadow" : "", sc.mean, sc.p95,
                  sc.max, r.slit_px, r.departed, r.chroma_moved, r.chroma_retreated,
                  r.outer_reading ? ", the outer reading" : "");
    assert_int_equal(crossings(r.xy, r.count), 0);
    assert_true(largest_step(r.xy, r.count) <= 2.0);
    assert_true(sc.mean < 0.5);
    assert_true(sc.p95 < 1.0);
    assert_true(sc.max < 3.0);
    if (slit)
        *slit = r.slit_px;
    if (departed)
        *departed = r.departed;
    if (chroma)
        *chroma = r.chroma_moved;
    if (outer)
        *outer = r.outer_reading;
    mc_contour_result_free(&r);
    studio_free(&f);
    return sc.max;
}

static double contact_frame(int style, int colour, unsigned seed)
{
    return scored_case(style, colour, seed, 1, NULL, NULL, NULL, NULL);
}

static void contact_shadow(void **state)
{
    (void)state;
    double worst = 0;
    for (int k = 0; k < 3; k++)
        for (int style = 0; style < 4; style++)
            for (int colour = 0; colour < 3; colour++) {
                unsigned seed = k ? 420u + 12u * (unsigned)(k - 1) + (unsigned)(3 * style + colour)
                                  : 400u + (unsigned)(3 * style + colour);
                worst = fmax(worst, contact_frame(style, colour, seed));
            }
    /* and a grey coupe whose highlight band ends under the faint outline of its deck: the
     * polish followed the band's edge down there and came back by a jump, a notch 8 px
     * deep (seed 319), now dropped */
    worst = fmax(worst, contact_frame(3, 1, 319));
    /* and a dark SUV whose rear tyre's circle, fitted at working resolution, ends 1.5 px
     * short of the strip's bottom: it must still cut the strip under the tyre (15.8 px,
     * the contour along the strip, where the circle had to reach within 1.5 px) */
    worst = fmax(worst, contact_frame(2, 2, 1485));
    print_message("contact shadow: 38 frames, worst max %.2f px\n", worst);
}

static void grey_band_seeds(void **state)
{
    (void)state;
    /* the open case over more seeds: six per style beyond the soft_shadow test's two, at
     * the floor (a dip to the band's edge where there is no outline to find is bridged
     * from the flanks, and a pocket's faint outline is filled in where its peak runs
     * into the band's); then ten fresh seeds per style, mean and p95 at the floor, the
     * max at the level reached, and how many meet the 3 px floor */
    double worst = 0;
    for (int style = 0; style < 4; style++)
        for (unsigned seed = 2; seed < 8; seed++) {
            int ok;
            studio_score sc = run_frame(style, 1, 100u + 13 * seed + (unsigned)(3 * style + 1), 1, 1, &ok);
            assert_true(ok);
            assert_true(sc.mean < 0.5);
            assert_true(sc.p95 < 1.0);
            assert_true(sc.max < 3.0);
            worst = sc.max > worst ? sc.max : worst;
        }
    print_message("grey body with a band: 24 of 24 frames under the 3 px floor, worst max %.2f px\n", worst);
    int met = 0, all = 0;
    worst = 0;
    for (int style = 0; style < 4; style++)
        for (unsigned seed = 300; seed < 310; seed++) {
            int ok;
            studio_score sc = run_frame(style, 1, seed, 1, 1, &ok);
            assert_true(ok);
            assert_true(sc.mean < 0.5);
            assert_true(sc.p95 < 1.0);
            assert_true(sc.max < GREY_BAND_MAX_PX);
            met += sc.max < 3.0;
            all++;
            worst = sc.max > worst ? sc.max : worst;
        }
    print_message("grey body with a band, seeds 300-309: %d of %d frames under the 3 px floor, worst max %.2f px\n",
                  met, all, worst);
    assert_true(met >= GREY_BAND_MET);
}

/* A grey SUV whose band runs out through its tail at the backdrop's brightness: the
 * mask had a slit along the band, 1-4 working px thick and a third of the body long,
 * and the snake followed it in (mean 12-17 px, max 134-140 px, before). The slit is
 * filled now. And one whose slit's slanted edge left a wedge a row tall and shorter
 * than a slit, which the snake followed 20 px in (seed 720 with a contact shadow,
 * 19.8 px before): it goes with the rest of the slit. */
static void band_slit(void **state)
{
    (void)state;
    static const unsigned seeds[][2] = {{338, 0}, {338, 1}, {339, 0}, {339, 1}, {720, 1}};
    for (size_t k = 0; k < sizeof seeds / sizeof seeds[0]; k++) {
        size_t slit;
        scored_case(2, 1, seeds[k][0], (int)seeds[k][1], &slit, NULL, NULL, NULL);
        assert_true(slit > 0);
    }
}

/* A grey sedan's and coupe's deck under a band as bright as the backdrop, with a
 * contact shadow (seed 306): a sliver 3-4 px thick, a few levels off the backdrop, too
 * thin for the pocket fill; the polish stopped on the band's falloff (3.5 and 4.2 px,
 * before). The points there move out to where the frame departs from the backdrop. */
static void thin_sliver(void **state)
{
    (void)state;
    for (int style = 0; style < 4; style += 3) {
        size_t departed;
        scored_case(style, 1, 306, 1, NULL, &departed, NULL, NULL);
        assert_true(departed > 0);
    }
}

/* A grey coupe's roof under a band a few levels brighter than the backdrop, over the
 * body's darker shading, with a contact shadow (seed 1473): the contour dipped 5 px in
 * to the band's lower edge (6.25 px). The last outer-step pass takes the departures to
 * the other side of the backdrop's level, and the points move out to the band's faint
 * outer step. */
static void bright_band_step(void **state)
{
    (void)state;
    size_t departed;
    scored_case(3, 1, 1473, 1, NULL, &departed, NULL, NULL);
    assert_true(departed > 0);
}

enum { WANT_CHROMA = 1, WANT_OUTER = 2 };

/* the grey frames cases[k] = {style, seed, contact} through scored_case (floor asserted
 * on each); with WANT_CHROMA in want, each must also have had points moved onto a band's
 * chroma; with WANT_OUTER, the outer reading must have won. Prints the worst max under
 * name. */
static void grey_cases(const char *name, const int (*cases)[3], int n, int want)
{
    double worst = 0;
    for (int k = 0; k < n; k++) {
        size_t moved = 0;
        int outer = 0;
        worst = fmax(worst, scored_case(cases[k][0], 1, (unsigned)cases[k][1], cases[k][2], NULL, NULL, &moved, &outer));
        if (want & WANT_CHROMA)
            assert_true(moved > 0);
        if (want & WANT_OUTER)
            assert_true(outer);
    }
    print_message("%s: %d frames, worst max %.2f px\n", name, n, worst);
}

/* Grey bodies whose band meets the outline over a long stretch of the deck or the
 * tail's top corner, at the backdrop's brightness: the polish followed the band's
 * falloff there, a dip 7-10 px deep and 20-40 points long with rough flanks (coupes
 * 310, 435 and 437 and sedan 428, 6.7-8 px before), now bridged from its flanks; and a
 * coupe whose tail notch was left by a jump after 11 points (seed 333 with a contact
 * shadow, 10 px before), now dropped as a shorter one was.
 * And the wedge a band leaves on a sloping deck: the contour drops to the band's edge,
 * runs along it and meets the outline 30-60 px on, its flanks rough where the edge is
 * faint (sedan 310, coupes 514, 528 and 539: 10.3, 7.0, 6.7 and 9.0 px before), now
 * bridged by the fitted-flank and long-reach tries. And a coupe's concave rear window,
 * no dip, that a late start bridged from the flat roof, the curve 3 px out over the
 * backdrop (631 with a contact shadow, 3.04 -> 1.69 px since those tries want the dip's
 * points 3 px inside its chord). And a sedan's deck where the band meets the outline
 * over 73 px, too long for a 64 px reach, the dip's rough end 0.6 px out past the curve
 * (1029 without and with a contact shadow, 9.35 and 9.48 px before). And a coupe's
 * straight deck whose dip a blip cut off from its flanks, two points 2 px out just past
 * its first mark (1183 with a contact shadow, 3.59 px before): it is tried again
 * passing over the blip. */
static void top_dips(void **state)
{
    (void)state;
    static const int cases[][3] = {{3, 310, 0}, {3, 435, 0}, {3, 437, 0},  {0, 428, 0},  {3, 333, 1},
                                   {0, 310, 0}, {3, 514, 0}, {3, 528, 0},  {3, 539, 0},  {3, 530, 1},
                                   {0, 528, 1}, {3, 631, 1}, {0, 1029, 0}, {0, 1029, 1}, {3, 1183, 1}};
    grey_cases("dips on the top", cases, (int)(sizeof cases / sizeof cases[0]), 0);
}

/* Sedan decks where a band at the backdrop's brightness meets the outline as the deck
 * rounds into the tail, the contour along the band's edge for 40-80 px, and the
 * shortest bridge ended on that edge still: a far first try (530 6.89 -> 1.60 px, with
 * a contact shadow 3.51 -> 1.52; 721 4.07 -> 1.96, 5.35 -> 1.90) and the long reach's
 * deepest chord (607 5.46 -> 1.52, 3.59 -> 2.28; 809 with one 3.24 -> 2.12; from further
 * back, 809 4.49 -> 2.28 and 811 3.53 -> 2.26) bridge them to where the outline comes
 * out; so does the deepest chord over a short deep notch at a tail corner (sedan 437
 * with a contact shadow 4.06 -> 2.38, coupe 1013 5.35 -> 1.18). With the frames where a
 * far or most outward chord went out over a gradual deck, a windscreen's concave foot or
 * a shallower dip while the tries were looser (sedans 310 with a contact shadow, 420 and
 * 539 with one, SUVs 307 with one and 407, coupes 424 and 734: 3.1-3.4 px). And sedan
 * 1493, whose rear window's concave foot made two marks from which the late start
 * reached a band's notch 85 points on, its chord 3 px out over the concave outline
 * between (3.19 -> 2.19 px): the long reach bridges the dip its marks make. */
static void deck_ends(void **state)
{
    (void)state;
    static const int cases[][3] = {{0, 530, 0}, {0, 530, 1}, {0, 721, 0}, {0, 721, 1},  {0, 607, 0},
                                   {0, 607, 1}, {0, 809, 1}, {0, 437, 1}, {3, 1013, 0}, {0, 310, 1},
                                   {0, 420, 0}, {0, 539, 1}, {2, 307, 1}, {2, 407, 0},  {3, 424, 0},
                                   {3, 734, 0}, {0, 809, 0}, {0, 811, 0}, {0, 1493, 0}};
    grey_cases("deck ends", cases, (int)(sizeof cases / sizeof cases[0]), 0);
}

/* Bridges that went out over the backdrop: a long reach from a hidden deck over a tail
 * whose outline is a visible sharp step (coupe 1016 3.74 -> 1.86 px, SUV 638 with a
 * contact shadow 4.01 -> 1.95, coupe 721 3.89 -> 1.37: the curve's points go back onto
 * the step that the contour before the bridge lay on), a deepest chord that slid
 * along a straight deck into the tail's corner (sedan 517 with a contact shadow 3.27 ->
 * 2.46, coupe 721 with one 3.52 -> 1.38: the shortest within 0.15 px of its depth), and
 * a long reach's curve over a soft falloff, out over the backdrop's grey past a band
 * that keeps the body's tint (sedan 939 3.43 -> 2.38: the curve goes back in onto the
 * tint's edge). And bows past bands of a fainter tint, 4.1-4.9/255 off the backdrop's
 * grey (sedan 1220's deck 3.30 -> 1.90, sedan 1244's tail with a contact shadow 3.04 ->
 * 1.59), or whose tint's edge JPEG smeared over the point's own samples (coupe 1167's
 * tail, 0.26-0.27 of the way to the body's chroma 1 px in: 3.29 -> 1.28). And a visible
 * sharp edge under a curve out over the backdrop, the tint's crossing lagging behind it
 * (coupe 1364's tail, 3.46 -> 2.66: the points go onto the luminance step). */
static void bridges_off_backdrop(void **state)
{
    (void)state;
    static const int cases[][3] = {{3, 1016, 0}, {2, 638, 1},  {3, 721, 0},  {3, 721, 1},  {0, 517, 1}, {3, 600, 0},
                                   {0, 939, 0},  {0, 1220, 0}, {0, 1244, 1}, {3, 1167, 0}, {3, 1364, 0}};
    grey_cases("bridges off the backdrop", cases, (int)(sizeof cases / sizeof cases[0]), 0);
}

/* where the polish follows a band's edge into a grey body and jumps back out: 12 or more
 * points inside the chord over the jumps, on the tails of two coupes (511 and 412), both
 * with a contact shadow (10.1 and 8.0 px before they were dropped); and the point before
 * the jump, the polish's first step off the outline, 3.2 px inside the chord past it
 * (coupe 1247's tail corner: 3.18 px before it went too) */
static void band_excursions(void **state)
{
    (void)state;
    static const int cases[][3] = {{3, 511, 1}, {3, 412, 1}, {3, 1247, 0}};
    grey_cases("band excursions", cases, (int)(sizeof cases / sizeof cases[0]), 0);
}

/* A notch of a few points where the contour dropped to a band's lower edge between two
 * stretches on the outline, the band still of the body's tint (sedan 1066's deck, 3.12
 * -> 1.32 px: the chord takes its place). And three frames that the band's chroma reach
 * (coupe 527 with a contact shadow) and the outer reading (SUV 933, coupe 709 with a
 * contact shadow) had mended, where the nearest ridge's reading with its notches filled
 * now wins (2.17 -> 1.65, 2.08 -> 2.11 and 1.96 -> 1.38 px). And a notch of 15 points
 * where a band meets the rounded corner into the tail, 0.15 times its chord deep (coupe
 * 1399, 3.87 -> 1.59 px: the corner's walk; on the first walk, before the spikes went,
 * coupe 1167, held in bridges_off_backdrop, went 1.28 -> 3.29 px), and one further down
 * the corner, its chord facing 67 degrees off straight up (coupe 1491, 3.02 -> 1.65 px),
 * and a fold there 4.5 px inside its 10.4 px chord under a band with no tint to tell it
 * by (coupe 1487, 5.87 -> 1.76 px: taken by its depth alone). */
static void tinted_notches(void **state)
{
    (void)state;
    static const int cases[][3] = {{0, 1066, 0}, {3, 527, 1},  {2, 933, 0}, {3, 709, 1},
                                   {3, 1399, 0}, {3, 1491, 0}, {3, 1487, 0}};
    grey_cases("tinted notches", cases, (int)(sizeof cases / sizeof cases[0]), 0);
}

/* An S-shaped bridge whose outward lobe lies over the backdrop goes onto its chord
 * (sedan 1106 with a contact shadow, 3.68 -> 1.26 px: the outline runs 1 px inside the
 * chord, the lobe 2.6 px out), the whole bridge, its inward lobe too (coupe 1310, the
 * inward lobe 3.59 px under a straight fastback while only the outward one went onto
 * the chord: 2.43 px); with the frames where the outline does bulge out along
 * such a lobe, whose band differs from the backdrop there by 3-4/255 (sedans 607 and 809
 * with a contact shadow: held to the chord, 2.97 and 2.81 px), and a coupe whose band at
 * the backdrop's brightness the lobe's test must leave (437: 2.74 px with a looser one). */
static void bridge_lobes(void **state)
{
    (void)state;
    static const int cases[][3] = {{0, 1106, 1}, {0, 607, 1}, {0, 809, 1}, {3, 437, 0}, {3, 1310, 0}};
    grey_cases("bridge lobes", cases, (int)(sizeof cases / sizeof cases[0]), 0);
}

/* A pocket's side lines no longer clear the edges that run along them: the rows by the
 * tail's corner of sedan 1293 with a contact shadow, with no peak of their own, had
 * cleared the deck's own outline (4.95 -> 1.35 px). */
static void side_pockets(void **state)
{
    (void)state;
    static const int cases[][3] = {{0, 1293, 1}};
    grey_cases("side pockets", cases, 1, 0);
}

/* A dip round the top's corner under a band at the backdrop's brightness: the contour
 * drops off the roof to the band's lower edge and runs along it to the tail, 4 px inside
 * the corner (coupe 707 4.07 -> 1.32 px; sedan 426 2.76 -> 1.47); the curve from the roof
 * to the tail rounds it where the band keeps the body's tint. On sedan 633 the nearest
 * ridge's reading so bridged now has the larger area and wins over the outer reading,
 * which had mended it (1.67 -> 1.47 px). With the corners that are
 * the outline's own, where such a curve goes out over the backdrop (coupe 314's tail,
 * both cases, and sedan 505's with a contact shadow: 4.36, 2.83 and 3.12 px with flanks
 * straight to 1.2 px and any dip, not one 6 px inside its chord), and coupe 1092, whose
 * band is 3.8/255 brighter than the backdrop (2.91 px where that counted as its
 * brightness). Coupe 1296's band is brighter still, 4.8/255, but there the corner's
 * curve lies on the body's darker rim, of the body's chroma (7.01 -> 1.76 px; on 1092
 * the curve lies over the chroma's bleed). And dips whose band runs 40 px and more from
 * the drop to the corner, past a 40 px reach (coupe 1358, both cases, 3.46 and 3.57 ->
 * 2.08 and 1.38 px; sedan 1387's deck into its tail, 7.73 -> 1.51). And a band that
 * crosses the tail's side at the backdrop's brightness, half way from the curve to the
 * dip 10-12/255 darker than the backdrop, the curve on the body's rim (coupe 1344, both
 * cases, 7.69 and 7.88 -> 1.41 and 1.61 px). And a grey band with no tint to tell it,
 * 3.5/255 brighter than the backdrop round the corner, told by its faint step (coupe
 * 1362, both cases, 8.54 and 5.31 -> 1.19 and 1.49 px), with coupe 1222, whose corner
 * is its own (3.21 px where a dip 4.5 px inside its chord had the chroma's say). And
 * sedan 1451 with a contact shadow, its band 3.8/255 brighter, the curve in the tint's
 * JPEG bleed with the body's dark rim 1.5 px inside it (3.25 -> 1.40 px), and coupe
 * 1501, whose contour came up out of the band onto a straight deck 23 points before
 * the corner, the corner's curve 3.6 px out over the backdrop above it (3.58 -> 1.37). */
static void band_corners(void **state)
{
    (void)state;
    static const int cases[][3] = {{3, 707, 0},  {0, 426, 0},  {0, 633, 0},  {3, 314, 0},  {3, 314, 1},  {0, 505, 1},
                                   {3, 1092, 0}, {3, 1296, 0}, {3, 1358, 0}, {3, 1358, 1}, {0, 1387, 0}, {3, 1344, 0},
                                   {3, 1344, 1}, {3, 1362, 0}, {3, 1362, 1}, {3, 1222, 0}, {0, 1451, 1}, {3, 1501, 0}};
    grey_cases("band corners", cases, (int)(sizeof cases / sizeof cases[0]), 0);
}

/* A bulge's chord that would cut the top's corner through a band of the body's chroma
 * at the backdrop's brightness stays: coupe 1140's tail, where the run to drop is a flat
 * mesa of the chroma's bleed followed by the corner itself (3.11 -> 2.51 px; its chord
 * went 3 px inside the corner). With the bulges that must still go: coupe 1139's, a mesa
 * on a straight roof over the same bleed (3.30 px where the band's test alone kept it:
 * the flanks must turn too), and sedan 505's with a contact shadow, at the tail's
 * corner, its middle darker than the backdrop (2.83 px where the turn alone kept it). */
static void bulge_corners(void **state)
{
    (void)state;
    static const int cases[][3] = {{3, 1140, 0}, {3, 1139, 0}, {0, 505, 1}};
    grey_cases("bulge corners", cases, (int)(sizeof cases / sizeof cases[0]), 0);
}

/* The chroma snap under a sliver, run by run: a run that the polish kept within 2.5 px
 * of the chroma's half-crossing stays where the polish put it (coupe 536 with a contact
 * shadow, 3.7 px before: on its slanted tail the half-crossing lies out from the
 * outline); a spike between two snapped dips goes onto the line (sedan 532, 3.4 px
 * before). The others are frames where a run that does reach deeper must still be
 * moved whole (sedans 312 and 319, coupes 319 and 428: a rule that snapped point by
 * point, or only near the band's edge, left them at 3.0-6.1 px). And frames where the
 * JPEG's chroma, kept at half resolution in blocks, has its edge run flat along a block
 * row 2-3 px out past a slanted outline: the moved points go onto the faint luminance
 * step near them (coupe 911 3.27 -> 1.52 px, with a contact shadow 3.50 -> 1.78; sedan
 * 922 3.05 -> 1.33). */
static void chroma_snap_runs(void **state)
{
    (void)state;
    static const int cases[][3] = {{3, 536, 1}, {0, 532, 0}, {0, 312, 0}, {0, 319, 0}, {3, 319, 0},
                                   {3, 428, 0}, {3, 911, 0}, {3, 911, 1}, {0, 922, 0}};
    grey_cases("chroma snap runs", cases, (int)(sizeof cases / sizeof cases[0]), 0);
}

/* Grey coupes whose contour lay on the band's lower edge, 4 px inside, where the band
 * meets the sloping tail at the backdrop's brightness: the band's chroma takes them out
 * to the outline (coupe 516 4.04 -> 2.33 px, 518 with a contact shadow 4.17 -> 1.98;
 * 527 with a contact shadow, 3.26 -> 2.17, is now mended by the tinted notches'
 * reading, see tinted_notches), and one whose band is only faintly off the backdrop's
 * chroma but brighter than it (coupe 530 4.30 -> 2.59). */
static void chroma_band_reach(void **state)
{
    (void)state;
    static const int cases[][3] = {{3, 516, 0}, {3, 516, 1}, {3, 518, 0}, {3, 518, 1}, {3, 530, 0}};
    grey_cases("chroma band reach", cases, (int)(sizeof cases / sizeof cases[0]), WANT_CHROMA);
}

/* Grey frames whose contour went out over the backdrop: a spike or a mesa of a few
 * points that a JPEG block's chroma drew out past the top (sedan 426 3.67 -> 2.76 px,
 * 426 with a contact shadow 3.90 -> 2.34, 505 with one 3.35 -> 1.49), a low bulge the
 * snake bowed out over a straight flank where the band meets it at the backdrop's
 * brightness (SUV 424's tail, 3.12 -> 2.02), and a coupe's tail corner that a bridge
 * rounded 4 px out (314 3.94 -> 1.47, with a contact shadow 3.78 -> 1.71); with the
 * frames whose notches at a corner must still be bridged (coupe 408 with a contact
 * shadow, sedan 330, coupe 412) and whose rounded tail corner, at the band's chroma,
 * must not be cut by a bulge's chord (coupe 516, in chroma_band_reach). And a jog on a
 * sedan's deck, a spike 3 px out over the backdrop beside a notch 4.6 px in to the
 * band's edge: the run over both goes, not the spike's chord to the notch's foot (1293
 * 4.65 -> 1.35 px). */
static void spikes_and_corners(void **state)
{
    (void)state;
    static const int cases[][3] = {{0, 426, 0}, {0, 426, 1}, {0, 505, 1}, {2, 424, 0}, {3, 314, 0},
                                   {3, 314, 1}, {3, 408, 1}, {0, 330, 0}, {3, 412, 0}, {0, 1293, 0}};
    grey_cases("spikes and corners", cases, (int)(sizeof cases / sizeof cases[0]), 0);
}

/* Grey frames where a bridge's end lay on a small bump 1.5-3 px out over the backdrop,
 * its curve tilted out with it (sedan 817 with a contact shadow 3.36 -> 1.64 px, 816
 * with one 3.89 -> 1.87, coupe 818 3.83 -> 1.68 and with a contact shadow 3.97 -> 1.65,
 * 837 with one 3.14 -> 2.79, sedan 633 with one 5.88 -> 1.55): small spikes go before
 * the bridges too. A coupe's rounded tail corner, at the backdrop's brightness, that
 * went for a spike's chord (705, 3.33 -> 2.95): a spike sticks out past its flanks'
 * lines. A sedan's deck where the bridge's curve ended short of a faint step (820,
 * 3.05 -> 1.86): the outer step's reach runs again after the bridges. With the frames
 * whose bigger or fainter bumps before a band's dip are the outline the bridge needs
 * as its end (coupes 426 and 514 with a contact shadow, 503). */
static void bridge_ends(void **state)
{
    (void)state;
    static const int cases[][3] = {{0, 817, 1}, {0, 816, 1}, {3, 818, 0}, {3, 818, 1}, {3, 837, 1}, {0, 633, 1},
                                   {3, 705, 0}, {0, 820, 0}, {3, 426, 1}, {3, 514, 1}, {3, 503, 0}};
    grey_cases("bridge ends", cases, (int)(sizeof cases / sizeof cases[0]), 0);
}

/* Grey bodies whose highlight band's edge, a few px inside, is nearer the snake and
 * stronger than the faint outline above it, so the nearest-ridge polish took the band's
 * edge (coupes 938 5.21 px before, 1013 with a contact shadow 5.46, 1016 with one 4.48,
 * 439 with one 3.05): the contour of the outermost ridges on the top has the larger
 * area and wins. (SUV 933, 5.12 px, and coupe 709 with a contact shadow, 4.81, are now
 * mended by the nearest ridge's reading with its tinted notches filled, see
 * tinted_notches; sedan 633's deck, 10.78 px, by that reading's bridge round the tail's
 * corner, see band_corners.) */
static void outer_reading(void **state)
{
    (void)state;
    static const int cases[][3] = {{3, 938, 0}, {3, 1013, 1}, {3, 1016, 1}, {3, 439, 1}};
    grey_cases("the outer reading", cases, (int)(sizeof cases / sizeof cases[0]), WANT_OUTER);
}

/* The two polishes on a made-up structure tensor: across a horizontal top, a faint
 * outline at y = 50 (0.4) above a band's edge at y = 54 (1.0), the contour's top at
 * y = 53. The nearest-ridge polish goes to the band's edge, the outer one to the
 * outline; the sides and the bottom, with no ridge, stay. Bad arguments are refused. */
static void polish_outer_ridge(void **state)
{
    (void)state;
    enum { W = 100, H = 100 };
    float *buf = calloc(3 * (size_t)W * H, sizeof *buf);
    assert_non_null(buf);
    mc_plane T[3];
    for (int k = 0; k < 3; k++)
        T[k] = (mc_plane){W, H, W, buf + (size_t)k * W * H};
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) /* Tyy: the strength across a horizontal edge */
            T[1].data[(size_t)y * W + x] =
                (float)(0.4 * exp(-(y - 50.0) * (y - 50.0) / 0.98) + 1.0 * exp(-(y - 54.0) * (y - 54.0) / 0.98));
    /* a rectangle x 20..80, y 53..90, clockwise on the screen, a point a pixel */
    double xy[2 * 200];
    size_t n = 0;
    for (int x = 20; x < 80; x++) xy[2 * n] = x, xy[2 * n + 1] = 53, n++;
    for (int y = 53; y < 90; y++) xy[2 * n] = 80, xy[2 * n + 1] = y, n++;
    for (int x = 80; x > 20; x--) xy[2 * n] = x, xy[2 * n + 1] = 90, n++;
    for (int y = 90; y > 53; y--) xy[2 * n] = 20, xy[2 * n + 1] = y, n++;
    double a[2 * 200], b[2 * 200];
    memcpy(a, xy, sizeof a);
    memcpy(b, xy, sizeof b);
    assert_int_equal(mc_contour_polish_tensor(T, a, n, 6.0), MC_OK);
    assert_int_equal(mc_contour_polish_outer(T, b, n, 6.0), MC_OK);
    for (size_t i = 5; i < 55; i++) { /* the top, away from its corners */
        assert_true(fabs(a[2 * i + 1] - 54.0) < 0.1);
        assert_true(fabs(b[2 * i + 1] - 50.0) < 0.1);
        assert_true(fabs(a[2 * i] - xy[2 * i]) < 1e-9 && fabs(b[2 * i] - xy[2 * i]) < 1e-9);
    }
    for (size_t i = 66; i < 150; i++) { /* the right side and the bottom */
        assert_true(fabs(b[2 * i] - xy[2 * i]) < 1e-9 && fabs(b[2 * i + 1] - xy[2 * i + 1]) < 1e-9);
        assert_true(fabs(a[2 * i] - xy[2 * i]) < 1e-9 && fabs(a[2 * i + 1] - xy[2 * i + 1]) < 1e-9);
    }
    mc_plane bad[3] = {T[0], T[1], T[2]};
    bad[2].w = W - 1;
    assert_int_equal(mc_contour_polish_outer(bad, b, n, 6.0), MC_ERR_INVALID_ARG);
    assert_int_equal(mc_contour_polish_outer(NULL, b, n, 6.0), MC_ERR_INVALID_ARG);
    assert_int_equal(mc_contour_polish_outer(T, b, 4, 6.0), MC_ERR_INVALID_ARG);
    assert_int_equal(mc_contour_polish_outer(T, b, n, NAN), MC_ERR_INVALID_ARG);
    free(buf);
}

static void clean_frames_meet_the_floor(void **state)
{
    (void)state;
    for (int style = 0; style < 4; style++)
        for (int colour = 0; colour < 3; colour += 2)
            for (unsigned seed = 1; seed <= 2; seed++) {
                int ok;
                studio_score sc = run(style, colour, seed * 7 + (unsigned)style, &ok);
                assert_true(ok);
                assert_true(sc.mean < 0.5);
                assert_true(sc.p95 < 1.0);
                assert_true(sc.max < 3.0);
            }
}

static void leaves(void **state)
{
    (void)state;
    for (unsigned seed = 1; seed <= 4; seed++) {
        int ok;
        studio_score sc = run(4, 0, 40u + seed, &ok);
        assert_true(ok);
        assert_true(sc.mean < 0.5);
        assert_true(sc.p95 < 1.0);
        assert_true(sc.max < 3.0);
    }
}

static void grey_bodies(void **state)
{
    (void)state;
    for (int style = 0; style < 4; style++) {
        int ok;
        studio_score sc = run(style, 1, 3u + (unsigned)style, &ok);
        assert_true(ok);
        assert_true(sc.mean < 0.5);
        assert_true(sc.p95 < 1.0);
        assert_true(sc.max < 3.0);
    }
}

static void soft_shadow(void **state)
{
    (void)state;
    /* the shadow under the body, the band across it: the whole studio frame. The
     * shadow is left out of the object mask (a darkened backdrop that fades in) */
    for (int style = 0; style < 5; style++)
        for (int colour = 0; colour < 3; colour++) {
            if (style == 4 && colour)
                continue;
            for (unsigned seed = 0; seed < 2; seed++) {
                int ok;
                unsigned sd = 100u + 13 * seed + (unsigned)(3 * style + colour);
                studio_score sc = run_frame(style, colour, sd, 1, 1, &ok);
                assert_true(ok);
                assert_true(sc.mean < 0.5);
                assert_true(sc.p95 < 1.0);
                assert_true(sc.max < 3.0);
            }
        }
    /* a grey body in its shadow, no band */
    for (int style = 0; style < 4; style++) {
        int ok;
        studio_score sc = run_frame(style, 1, 200u + (unsigned)style, 1, 0, &ok);
        assert_true(ok);
        assert_true(sc.mean < 0.5);
        assert_true(sc.p95 < 1.0);
        assert_true(sc.max < 3.0);
    }
}

static void antenna(void **state)
{
    (void)state;
    /* a thin dark antenna on the roof (6 x 70 px) is in the contour by default, and
     * off it with a minimum width: the body profile then meets the floor */
    studio p = {1280, 720, 0, 0, 61, 1, 1, 90, 0.008, 0.7, 0, 0, 0};
    studio_frame f;
    assert_true(studio_render(&p, &f));
    double top = 1e9, ax = 0;
    for (size_t i = 0; i < f.truth_n; i++)
        if (f.truth[2 * i + 1] < top) {
            top = f.truth[2 * i + 1];
            ax = f.truth[2 * i];
        }
    for (int y = (int)top - 70; y < (int)top - 1; y++) /* standing on the roof */
        for (int x = (int)ax - 3; x < (int)ax + 3; x++)
            for (int k = 0; k < 3; k++)
                f.rgb[(size_t)k * 1280 * 720 + (size_t)y * 1280 + x] = 0.12f;
    mc_plane ch[3];
    studio_planes(&f, 1280, 720, ch);
    mc_contour_params cp;
    memset(&cp, 0, sizeof cp);
    for (int pass = 0; pass < 2; pass++) {
        cp.min_width_px = pass ? 16 : 0;
        mc_contour_result r;
        assert_int_equal(mc_contour_find(ch, 3, NULL, NULL, &cp, &r), MC_OK);
        studio_score sc = studio_compare(&f, r.xy, r.count);
        print_message("antenna, min width %g px: mean %.3f px, p95 %.3f px, max %.3f px\n", cp.min_width_px, sc.mean,
                      sc.p95, sc.max);
        if (pass) {
            assert_true(sc.mean < 0.5);
            assert_true(sc.p95 < 1.0);
            assert_true(sc.max < 3.0);
        } else
            assert_true(sc.max > 50); /* the antenna's tip, 70 px up */
        mc_contour_result_free(&r);
    }
    studio_free(&f);
}

static void background_plate(void **state)
{
    (void)state;
    /* an empty-studio shot of the same set (--background): the object is what differs
     * from it, and its shadow, darker than the plate but of its colour, is left out */
    for (int style = 0; style < 4; style++)
        for (int colour = 0; colour < 3; colour += 2) {
            studio p = {1280, 720, style, colour, 300u + (unsigned)(3 * style + colour), 1, 1, 90, 0.008, 0.7, 0, 0, 0};
            studio_frame f;
            assert_true(studio_render(&p, &f));
            float *plate = malloc(sizeof(float) * 3 * 1280 * 720);
            assert_non_null(plate);
            assert_true(studio_plate(&p, plate));
            mc_plane ch[3], bg[3];
            for (int k = 0; k < 3; k++) {
                ch[k] = (mc_plane){1280, 720, 1280, f.rgb + (size_t)k * 1280 * 720};
                bg[k] = (mc_plane){1280, 720, 1280, plate + (size_t)k * 1280 * 720};
            }
            mc_contour_result r;
            assert_int_equal(mc_contour_find(ch, 3, NULL, bg, NULL, &r), MC_OK);
            studio_score sc = studio_compare(&f, r.xy, r.count);
            print_message("%-9s %-4s with a plate: mean %.3f px, p95 %.3f px, max %.3f px, shadow %.1f %% left out\n",
                          style_name[style], colour_name[colour], sc.mean, sc.p95, sc.max, 100 * r.shadow_frac);
            assert_true(sc.mean < 0.5);
            assert_true(sc.p95 < 1.0);
            assert_true(sc.max < 3.0);
            assert_true(r.shadow_frac > 0.01);
            mc_contour_result_free(&r);
            free(plate);
            studio_free(&f);
        }
}

static void bad_frames(void **state)
{
    (void)state;
    int w = 320, h = 240;
    size_t n = (size_t)w * h;
    float *rgb = malloc(sizeof(float) * 4 * n);
    mc_plane ch[3];
    for (int k = 0; k < 3; k++)
        ch[k] = (mc_plane){w, h, (size_t)w, rgb + (size_t)k * n};
    mc_contour_result r;
    /* blank */
    for (size_t i = 0; i < 3 * n; i++)
        rgb[i] = 0.8f;
    assert_int_equal(mc_contour_find(ch, 3, NULL, NULL, NULL, &r), MC_ERR_NUMERIC);
    assert_null(r.xy);
    /* noise only */
    unsigned s = 5;
    for (size_t i = 0; i < 3 * n; i++)
        rgb[i] = 0.5f + 0.01f * (float)(studio_rand(&s) - 0.5);
    assert_int_equal(mc_contour_find(ch, 3, NULL, NULL, NULL, &r), MC_ERR_NUMERIC);
    /* an object running off the right edge: a contour, flagged */
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int k = 0; k < 3; k++)
                rgb[(size_t)k * n + (size_t)y * w + x] = (x > 150 && y > 60 && y < 180) ? 0.2f : 0.85f;
    assert_int_equal(mc_contour_find(ch, 3, NULL, NULL, NULL, &r), MC_OK);
    assert_true(r.touches_border);
    double xmin = 1e9;
    for (size_t i = 0; i < r.count; i++)
        xmin = fmin(xmin, r.xy[2 * i]);
    assert_true(fabs(xmin - 150.5) < 1.0);
    mc_contour_result_free(&r);
    /* a cut-out: alpha gives the object even where the colour equals the backdrop */
    float *alpha = rgb + 3 * n;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double dx = x - 160, dy = y - 120;
            alpha[(size_t)y * w + x] = dx * dx + dy * dy < 60 * 60 ? 1.0f : 0.0f;
            for (int k = 0; k < 3; k++)
                rgb[(size_t)k * n + (size_t)y * w + x] = 0.85f;
        }
    mc_plane al = {w, h, (size_t)w, alpha};
    assert_int_equal(mc_contour_find(ch, 3, &al, NULL, NULL, &r), MC_OK);
    assert_true(r.from_alpha);
    double worst = 0;
    for (size_t i = 0; i < r.count; i++)
        worst = fmax(worst, fabs(hypot(r.xy[2 * i] - 160, r.xy[2 * i + 1] - 120) - 59.5));
    assert_true(worst < 2.0); /* the alpha edge, with nothing in the colour to polish on */
    mc_contour_result_free(&r);
    assert_int_equal(mc_contour_find(ch, 0, NULL, NULL, NULL, &r), MC_ERR_INVALID_ARG);
    free(rgb);
}

/* A cut-out's outline is its alpha's edge, even where the body is as dark as what the
 * cut left outside (a black bumper on a cut-out's black) and the body's own edge runs a
 * few pixels in: a disc, antialiased alpha, dark for its outer 3 px, light inside. */
static void cut_out_alpha_edge(void **state)
{
    (void)state;
    const int w = 640, h = 360;
    const double cx = 320.3, cy = 180.6, R = 120;
    size_t n = (size_t)w * h;
    float *buf = malloc(sizeof(float) * 4 * n);
    assert_non_null(buf);
    mc_plane ch[3];
    for (int k = 0; k < 3; k++)
        ch[k] = (mc_plane){w, h, (size_t)w, buf + (size_t)k * n};
    mc_plane al = {w, h, (size_t)w, buf + 3 * n};
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double r = hypot(x - cx, y - cy), a = R - r + 0.5;
            size_t i = (size_t)y * w + x;
            al.data[i] = (float)(a < 0 ? 0 : a > 1 ? 1 : a);
            for (int k = 0; k < 3; k++)
                ch[k].data[i] = r < R - 3 ? 0.8f : r < R + 0.5 ? 0.03f : 0.0f;
        }
    mc_contour_result res;
    assert_int_equal(mc_contour_find(ch, 3, &al, NULL, NULL, &res), MC_OK);
    assert_true(res.from_alpha);
    double worst = 0, mean = 0;
    for (size_t i = 0; i < res.count; i++) {
        double e = fabs(hypot(res.xy[2 * i] - cx, res.xy[2 * i + 1] - cy) - R);
        worst = fmax(worst, e);
        mean += e / (double)res.count;
    }
    print_message("cut-out with a dark rim: %zu points, mean %.3f px, max %.3f px off the alpha's edge\n", res.count,
                  mean, worst);
    assert_true(mean < 0.1); /* (on the rim's edge 3 px in: 2.9 and 3.7 px) */
    assert_true(worst < 0.5);
    mc_contour_result_free(&res);
    free(buf);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(clean_frames_meet_the_floor),
        cmocka_unit_test(leaves),
        cmocka_unit_test(grey_bodies),
        cmocka_unit_test(soft_shadow),
        cmocka_unit_test(antenna),
        cmocka_unit_test(background_plate),
        cmocka_unit_test(specular_band),
        cmocka_unit_test(grey_band_seeds),
        cmocka_unit_test(contact_shadow),
        cmocka_unit_test(band_slit),
        cmocka_unit_test(thin_sliver),
        cmocka_unit_test(bright_band_step),
        cmocka_unit_test(top_dips),
        cmocka_unit_test(deck_ends),
        cmocka_unit_test(bridges_off_backdrop),
        cmocka_unit_test(band_excursions),
        cmocka_unit_test(chroma_snap_runs),
        cmocka_unit_test(tinted_notches),
        cmocka_unit_test(bridge_lobes),
        cmocka_unit_test(band_corners),
        cmocka_unit_test(side_pockets),
        cmocka_unit_test(bulge_corners),
        cmocka_unit_test(chroma_band_reach),
        cmocka_unit_test(spikes_and_corners),
        cmocka_unit_test(bridge_ends),
        cmocka_unit_test(outer_reading),
        cmocka_unit_test(polish_outer_ridge),
        cmocka_unit_test(cut_out_alpha_edge),
        cmocka_unit_test(bad_frames),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
