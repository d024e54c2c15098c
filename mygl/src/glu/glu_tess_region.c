/*
 * glu_tess_region.c — the tessellator's geometry: from contours to the region a winding rule selects,
 * as triangles or as boundary loops.  Our own algorithm (not GLU's sweep line; docs/glu.md):
 *   1. vertices with identical (s, t) are merged (combine callback, as GLU does);
 *   2. every pair of edges is intersected: crossings create vertices through the combine callback
 *      (weights from L1 distances, as GLU's), vertices lying on another edge split it; repeated
 *      until no crossing remains, so the edges form a planar graph.  Points closer than 1e-10 of
 *      the polygon's extent to a line count as on it, and crossings that close to one found in
 *      the same pass reuse it, so concurrent edges meet in one vertex;
 *   3. coincident edges are merged into one with a signed multiplicity; the winding number on each
 *      side of each edge is found by casting a ray from its midpoint;
 *   4. edges with "inside" on exactly one side are the boundary; they are chained into loops with the
 *      inside on their left (taking the tightest turn at shared vertices);
 *   5. holes are joined to the loop that contains them by bridges (or at a shared vertex), and every
 *      resulting polygon is ear-clipped.
 * The triangles tile exactly the selected region; their order and shape differ from GLU's.
 */
#include "glu/glu_tess.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define TESS_PI 3.14159265358979323846

struct edge {
    int a, b;   /* vertex indices; after merging a < b */
    int mult;   /* signed multiplicity of a -> b */
};

struct vec {
    void *p;
    int n, cap;
    size_t elem;
};

static bool vec_push(struct vec *v, const void *x)
{
    if (v->n == v->cap) {
        int cap = v->cap ? v->cap * 2 : 16;
        void *p = realloc(v->p, (size_t)cap * v->elem);
        if (!p)
            return false;
        v->p = p;
        v->cap = cap;
    }
    memcpy((char *)v->p + (size_t)v->n * v->elem, x, v->elem);
    v->n++;
    return true;
}

#define VEC(type) { NULL, 0, 0, sizeof(type) }
#define AT(v, type, i) (((type *)(v).p)[i])

struct region {
    struct tess_vertex **verts;
    int *nverts, *cap;
    tess_combine_fn combine;
    void *combine_ctx;
    double eps;       /* snapping distance: 1e-10 of the extent */
    int pass_first;   /* first vertex created by the current intersection pass */
};

static inline double orient(const struct tess_vertex *a, const struct tess_vertex *b,
                            const struct tess_vertex *c)
{
    return (b->s - a->s) * (c->t - a->t) - (b->t - a->t) * (c->s - a->s);
}

static int add_vertex(struct region *r, const struct tess_vertex *v)
{
    if (*r->nverts == *r->cap) {
        int cap = *r->cap ? *r->cap * 2 : 64;
        struct tess_vertex *p = realloc(*r->verts, (size_t)cap * sizeof(*p));
        if (!p)
            return -1;
        *r->verts = p;
        *r->cap = cap;
    }
    (*r->verts)[*r->nverts] = *v;
    return (*r->nverts)++;
}

/* ---- 1. merging coincident vertices ---------------------------------------------------------- */

static const struct tess_vertex *sort_base;
static int cmp_st(const void *x, const void *y)
{
    const struct tess_vertex *a = &sort_base[*(const int *)x], *b = &sort_base[*(const int *)y];
    if (a->s != b->s)
        return a->s < b->s ? -1 : 1;
    if (a->t != b->t)
        return a->t < b->t ? -1 : 1;
    return *(const int *)x - *(const int *)y;
}

/* Groups the vertices 'ids' by identical (s, t) and sets rep[id] (indexed by vertex index) to the
 * first of each group; the others' data are combined into it (not "needed": without a callback the
 * first vertex's data stays, as in GLU). */
static bool merge_coincident(struct region *r, int *ids, int count, int *rep)
{
    sort_base = *r->verts;
    qsort(ids, (size_t)count, sizeof(int), cmp_st);
    for (int i = 0; i < count;) {
        int j = i + 1;
        const struct tess_vertex *v = *r->verts;
        while (j < count && v[ids[j]].s == v[ids[i]].s && v[ids[j]].t == v[ids[i]].t)
            j++;
        const int keep = ids[i];
        rep[keep] = keep;
        for (int k = i + 1; k < j; k++) {
            struct tess_vertex *vv = *r->verts;
            void *data[4] = { vv[keep].data, vv[ids[k]].data, NULL, NULL };
            const float w[4] = { 0.5f, 0.5f, 0, 0 };
            struct tess_vertex out = vv[keep];
            if (r->combine(r->combine_ctx, &out, data, w, false)) {
                (*r->verts)[keep].data = out.data;
                (*r->verts)[keep].has_data = out.has_data;
            }
            rep[ids[k]] = keep;
        }
        i = j;
    }
    return true;
}

/* ---- 2. intersections ------------------------------------------------------------------------ */

struct split {
    int edge;
    double param;
    int vertex;
};

static int cmp_split(const void *x, const void *y)
{
    const struct split *a = x, *b = y;
    if (a->edge != b->edge)
        return a->edge - b->edge;
    if (a->param != b->param)
        return a->param < b->param ? -1 : 1;
    return a->vertex - b->vertex;
}

static double edge_param(const struct tess_vertex *a, const struct tess_vertex *b, const struct tess_vertex *p)
{
    const double ds = b->s - a->s, dt = b->t - a->t;
    return ((p->s - a->s) * ds + (p->t - a->t) * dt) / (ds * ds + dt * dt);
}

static double l1(const struct tess_vertex *a, const struct tess_vertex *b)
{
    return fabs(a->s - b->s) + fabs(a->t - b->t);
}

/* A crossing of edges (a,b) and (c,d): the new vertex's coordinates are the weighted sum of the
 * four endpoints with GLU's weights (each edge contributes half, split by the L1 distances). */
static int make_intersection(struct region *r, int a, int b, int c, int d)
{
    struct tess_vertex *v = *r->verts;
    const double oa = orient(&v[c], &v[d], &v[a]), ob = orient(&v[c], &v[d], &v[b]);
    double u = oa / (oa - ob);
    if (u < 0) u = 0;
    if (u > 1) u = 1;
    struct tess_vertex x = { { 0, 0, 0 }, 0, 0, NULL, false };
    x.s = v[a].s + u * (v[b].s - v[a].s);
    x.t = v[a].t + u * (v[b].t - v[a].t);
    /* several edges through one point: reuse the crossing found first */
    for (int k = r->pass_first; k < *r->nverts; k++)
        if (fabs(v[k].s - x.s) + fabs(v[k].t - x.t) <= r->eps)
            return k;
    const int ids[4] = { a, b, c, d };
    double w[4];
    for (int e = 0; e < 2; e++) {
        const double t1 = l1(&v[ids[2 * e]], &x), t2 = l1(&v[ids[2 * e + 1]], &x);
        const double sum = t1 + t2;
        w[2 * e] = sum > 0 ? 0.5 * t2 / sum : 0.25;
        w[2 * e + 1] = sum > 0 ? 0.5 * t1 / sum : 0.25;
    }
    float wf[4];
    void *data[4];
    for (int k = 0; k < 4; k++) {
        wf[k] = (float)w[k];
        data[k] = v[ids[k]].data;
        for (int i = 0; i < 3; i++)
            x.coords[i] += w[k] * v[ids[k]].coords[i];
    }
    struct tess_vertex out = x;
    if (r->combine(r->combine_ctx, &out, data, wf, true)) {
        x.data = out.data;
        x.has_data = out.has_data;
    }
    return add_vertex(r, &x);
}

/* One pass over all edge pairs: collects the splits; returns their number or -1 on failure. */
static int find_splits(struct region *r, const struct vec *edges, struct vec *splits)
{
    const int n = edges->n;
    splits->n = 0;
    for (int i = 0; i < n; i++) {
        for (int j = i + 1; j < n; j++) {
            const struct edge e = AT(*edges, struct edge, i), f = AT(*edges, struct edge, j);
            struct tess_vertex *v = *r->verts;
            /* bounding boxes */
            const double eps = r->eps;
            if (fmax(v[e.a].s, v[e.b].s) + eps < fmin(v[f.a].s, v[f.b].s) ||
                fmax(v[f.a].s, v[f.b].s) + eps < fmin(v[e.a].s, v[e.b].s) ||
                fmax(v[e.a].t, v[e.b].t) + eps < fmin(v[f.a].t, v[f.b].t) ||
                fmax(v[f.a].t, v[f.b].t) + eps < fmin(v[e.a].t, v[e.b].t))
                continue;
            const double le = hypot(v[e.b].s - v[e.a].s, v[e.b].t - v[e.a].t);
            const double lf = hypot(v[f.b].s - v[f.a].s, v[f.b].t - v[f.a].t);
            /* orientations closer than eps to zero count as zero (the point is on the line) */
            double o1 = orient(&v[e.a], &v[e.b], &v[f.a]), o2 = orient(&v[e.a], &v[e.b], &v[f.b]);
            double o3 = orient(&v[f.a], &v[f.b], &v[e.a]), o4 = orient(&v[f.a], &v[f.b], &v[e.b]);
            if (fabs(o1) <= eps * le) o1 = 0;
            if (fabs(o2) <= eps * le) o2 = 0;
            if (fabs(o3) <= eps * lf) o3 = 0;
            if (fabs(o4) <= eps * lf) o4 = 0;
            /* a vertex lying inside the other edge splits it */
            const int pts[4] = { f.a, f.b, e.a, e.b };
            const double os[4] = { o1, o2, o3, o4 };
            bool touched = false;
            for (int k = 0; k < 4; k++) {
                const int p = pts[k];
                const struct edge g = k < 2 ? e : f;
                const double lg = k < 2 ? le : lf;
                if (os[k] != 0 || p == g.a || p == g.b)
                    continue;
                const double u = edge_param(&v[g.a], &v[g.b], &v[p]);
                if (u * lg > eps && (1 - u) * lg > eps) {
                    struct split sp = { k < 2 ? i : j, u, p };
                    if (!vec_push(splits, &sp))
                        return -1;
                    touched = true;
                }
            }
            if (touched || e.a == f.a || e.a == f.b || e.b == f.a || e.b == f.b)
                continue;
            if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
                const int x = make_intersection(r, e.a, e.b, f.a, f.b);
                if (x < 0)
                    return -1;
                v = *r->verts;
                struct split s1 = { i, edge_param(&v[e.a], &v[e.b], &v[x]), x };
                struct split s2 = { j, edge_param(&v[f.a], &v[f.b], &v[x]), x };
                if (!vec_push(splits, &s1) || !vec_push(splits, &s2))
                    return -1;
            }
        }
    }
    return splits->n;
}

/* Replaces every split edge by its pieces. */
static bool apply_splits(struct vec *edges, struct vec *splits)
{
    qsort(splits->p, (size_t)splits->n, sizeof(struct split), cmp_split);
    struct vec out = VEC(struct edge);
    int k = 0;
    for (int i = 0; i < edges->n; i++) {
        const struct edge e = AT(*edges, struct edge, i);
        int prev = e.a;
        while (k < splits->n && AT(*splits, struct split, k).edge == i) {
            const int x = AT(*splits, struct split, k).vertex;
            k++;
            if (x == prev || x == e.b)
                continue;
            struct edge piece = { prev, x, e.mult };
            if (!vec_push(&out, &piece))
                return false;
            prev = x;
        }
        struct edge last = { prev, e.b, e.mult };
        if (prev != e.b && !vec_push(&out, &last))
            return false;
    }
    free(edges->p);
    *edges = out;
    return true;
}

/* Merges coincident vertices among those the edges use, once intersections were added. */
static bool merge_new_vertices(struct region *r, struct vec *edges, int first)
{
    const int n = *r->nverts;
    if (n == first)
        return true;
    int *rep = malloc((size_t)n * sizeof(int));
    int *ids = malloc((size_t)n * sizeof(int));
    char *seen = calloc((size_t)n, 1);
    bool ok = rep && ids && seen;
    if (ok) {
        int count = 0;
        for (int i = 0; i < n; i++)
            rep[i] = i;
        for (int i = 0; i < edges->n; i++) {
            const struct edge e = AT(*edges, struct edge, i);
            if (!seen[e.a]) { seen[e.a] = 1; ids[count++] = e.a; }
            if (!seen[e.b]) { seen[e.b] = 1; ids[count++] = e.b; }
        }
        merge_coincident(r, ids, count, rep);
        for (int i = 0; i < edges->n; i++) {
            struct edge *e = &AT(*edges, struct edge, i);
            e->a = rep[e->a];
            e->b = rep[e->b];
        }
    }
    free(rep);
    free(ids);
    free(seen);
    return ok;
}

/* ---- 3. edge multiplicities and windings ----------------------------------------------------- */

static int cmp_edge(const void *x, const void *y)
{
    const struct edge *a = x, *b = y;
    if (a->a != b->a)
        return a->a - b->a;
    return a->b - b->b;
}

/* Normalises to a < b and merges duplicates; drops zero-length and cancelled edges. */
static void canonical_edges(struct vec *edges)
{
    int n = 0;
    for (int i = 0; i < edges->n; i++) {
        struct edge e = AT(*edges, struct edge, i);
        if (e.a == e.b)
            continue;
        if (e.a > e.b) {
            const int t = e.a;
            e.a = e.b;
            e.b = t;
            e.mult = -e.mult;
        }
        AT(*edges, struct edge, n++) = e;
    }
    qsort(edges->p, (size_t)n, sizeof(struct edge), cmp_edge);
    int m = 0;
    for (int i = 0; i < n;) {
        struct edge e = AT(*edges, struct edge, i);
        int j = i + 1;
        while (j < n && AT(*edges, struct edge, j).a == e.a && AT(*edges, struct edge, j).b == e.b)
            e.mult += AT(*edges, struct edge, j++).mult;
        if (e.mult != 0)
            AT(*edges, struct edge, m++) = e;
        i = j;
    }
    edges->n = m;
}

/* Winding numbers left and right of edge i (direction a -> b). */
static void edge_windings(const struct tess_vertex *v, const struct vec *edges, int i, int *left, int *right)
{
    const struct edge e = AT(*edges, struct edge, i);
    const double ps = 0.5 * (v[e.a].s + v[e.b].s), pt = 0.5 * (v[e.a].t + v[e.b].t);
    const double ds = v[e.b].s - v[e.a].s, dt = v[e.b].t - v[e.a].t;
    const bool horizontal_ray = fabs(dt) >= fabs(ds);
    int w = 0;
    for (int k = 0; k < edges->n; k++) {
        if (k == i)
            continue;
        const struct edge f = AT(*edges, struct edge, k);
        const struct tess_vertex *a = &v[f.a], *b = &v[f.b];
        if (horizontal_ray) {
            /* ray towards +s; an upward edge crossing it counts +1 */
            if ((a->t > pt) == (b->t > pt))
                continue;
            const double x = a->s + (pt - a->t) * (b->s - a->s) / (b->t - a->t);
            if (x > ps)
                w += b->t > a->t ? f.mult : -f.mult;
        } else {
            /* ray towards +t; a leftward edge crossing it counts +1 */
            if ((a->s > ps) == (b->s > ps))
                continue;
            const double y = a->t + (ps - a->s) * (b->t - a->t) / (b->s - a->s);
            if (y > pt)
                w += b->s < a->s ? f.mult : -f.mult;
        }
    }
    if (horizontal_ray) {
        if (dt > 0) { *left = w + e.mult; *right = w; }
        else { *left = w; *right = w - e.mult; }
    } else {
        if (ds > 0) { *left = w; *right = w - e.mult; }
        else { *left = w + e.mult; *right = w; }
    }
}

/* ---- 4. boundary loops ----------------------------------------------------------------------- */

struct dedge {
    int from, to;
};

static int cmp_dedge(const void *x, const void *y)
{
    const struct dedge *a = x, *b = y;
    if (a->from != b->from)
        return a->from - b->from;
    return a->to - b->to;
}

static bool is_boundary(const struct dedge *bd, int n, int from, int to)
{
    const struct dedge key = { from, to };
    return bsearch(&key, bd, (size_t)n, sizeof(key), cmp_dedge) != NULL;
}

/* Clockwise angle, in (0, 2 pi], from direction (ax, at) to direction (bx, bt). */
static double cw_angle(double ax, double at, double bx, double bt)
{
    double a = atan2(bx * at - bt * ax, ax * bx + at * bt);
    if (a <= 0)
        a += 2 * TESS_PI;
    return a;
}

/* Chains the boundary edges (sorted by origin) into loops. */
static bool trace_loops(const struct tess_vertex *v, const struct dedge *bd, int n, struct vec *loop_verts,
                        struct vec *loop_start)
{
    bool *used = calloc((size_t)(n ? n : 1), 1);
    if (!used)
        return false;
    for (int start = 0; start < n; start++) {
        if (used[start])
            continue;
        int zero = loop_verts->n;
        if (!vec_push(loop_start, &zero)) {
            free(used);
            return false;
        }
        int cur = start;
        for (int guard = 0; guard <= n; guard++) {
            used[cur] = true;
            if (!vec_push(loop_verts, &bd[cur].from)) {
                free(used);
                return false;
            }
            const int u = bd[cur].from, w = bd[cur].to;
            /* candidates: the edges leaving w */
            const struct dedge key = { w, -1 };
            int lo = 0, hi = n;
            while (lo < hi) {
                const int mid = (lo + hi) / 2;
                if (cmp_dedge(&bd[mid], &key) < 0)
                    lo = mid + 1;
                else
                    hi = mid;
            }
            int best = -1;
            double best_angle = 0;
            for (int k = lo; k < n && bd[k].from == w; k++) {
                if (used[k] && k != start)
                    continue;
                const double a = cw_angle(v[u].s - v[w].s, v[u].t - v[w].t, v[bd[k].to].s - v[w].s,
                                          v[bd[k].to].t - v[w].t);
                if (best < 0 || a < best_angle) {
                    best = k;
                    best_angle = a;
                }
            }
            if (best < 0 || best == start)
                break;
            cur = best;
        }
    }
    int end = loop_verts->n;
    free(used);
    return vec_push(loop_start, &end);
}

/* ---- 5. holes and ear clipping --------------------------------------------------------------- */

static double loop_area(const struct tess_vertex *v, const int *l, int n)
{
    double a = 0;
    for (int i = 0; i < n; i++) {
        const struct tess_vertex *p = &v[l[i]], *q = &v[l[(i + 1) % n]];
        a += (p->s - q->s) * (p->t + q->t);
    }
    return a * 0.5;
}

/* Even-odd containment of point (s, t) in the loop. */
static bool loop_contains(const struct tess_vertex *v, const int *l, int n, double s, double t)
{
    bool in = false;
    for (int i = 0; i < n; i++) {
        const struct tess_vertex *a = &v[l[i]], *b = &v[l[(i + 1) % n]];
        if ((a->t > t) != (b->t > t)) {
            const double x = a->s + (t - a->t) * (b->s - a->s) / (b->t - a->t);
            if (x > s)
                in = !in;
        }
    }
    return in;
}

static bool segments_touch(const struct tess_vertex *a, const struct tess_vertex *b, const struct tess_vertex *c,
                           const struct tess_vertex *d)
{
    const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
        return true;
    /* collinear touching */
    const struct tess_vertex *seg[4][3] = { { a, b, c }, { a, b, d }, { c, d, a }, { c, d, b } };
    const double os[4] = { o1, o2, o3, o4 };
    for (int k = 0; k < 4; k++) {
        if (os[k] != 0)
            continue;
        const struct tess_vertex *p = seg[k][0], *q = seg[k][1], *x = seg[k][2];
        if (x->s >= fmin(p->s, q->s) && x->s <= fmax(p->s, q->s) && x->t >= fmin(p->t, q->t) &&
            x->t <= fmax(p->t, q->t))
            return true;
    }
    return false;
}

/* Is direction d (from the polygon vertex at 'at') inside the interior wedge there? */
static bool in_wedge(const struct tess_vertex *v, int prev, int at, int next, double ds, double dt)
{
    const double ns = v[next].s - v[at].s, nt = v[next].t - v[at].t;
    const double ps = v[prev].s - v[at].s, pt = v[prev].t - v[at].t;
    /* counter-clockwise from next to prev is the inside; compare clockwise angles from prev */
    const double to_d = cw_angle(ps, pt, ds, dt), to_next = cw_angle(ps, pt, ns, nt);
    return to_d < to_next;
}

struct poly {
    int *v;
    int n, cap;
};

static bool poly_insert(struct poly *p, int at, const int *ins, int count)
{
    if (p->n + count > p->cap) {
        int cap = (p->n + count) * 2;
        int *q = realloc(p->v, (size_t)cap * sizeof(int));
        if (!q)
            return false;
        p->v = q;
        p->cap = cap;
    }
    memmove(p->v + at + count, p->v + at, (size_t)(p->n - at) * sizeof(int));
    memcpy(p->v + at, ins, (size_t)count * sizeof(int));
    p->n += count;
    return true;
}

static bool blocked(const struct tess_vertex *v, const int *l, int n, int m, int p)
{
    for (int i = 0; i < n; i++) {
        const int a = l[i], b = l[(i + 1) % n];
        if (a == m || b == m || a == p || b == p)
            continue;
        if (segments_touch(&v[m], &v[p], &v[a], &v[b]))
            return true;
    }
    return false;
}

/* Joins hole 'h' (n vertices, clockwise) into polygon 'poly'; 'others' are the holes not yet joined. */
static bool join_hole(const struct tess_vertex *v, struct poly *poly, const int *h, int n,
                      const int *const *others, const int *other_n, int other_count)
{
    /* a vertex shared with the polygon: splice there */
    for (int j = 0; j < n; j++) {
        for (int k = 0; k < poly->n; k++) {
            if (poly->v[k] != h[j])
                continue;
            const int prev = poly->v[(k + poly->n - 1) % poly->n], next = poly->v[(k + 1) % poly->n];
            const int hn = h[(j + 1) % n];
            if (!in_wedge(v, prev, poly->v[k], next, v[hn].s - v[h[j]].s, v[hn].t - v[h[j]].t))
                continue;
            int *ins = malloc((size_t)n * sizeof(int));
            if (!ins)
                return false;
            for (int i = 0; i < n; i++)
                ins[i] = h[(j + 1 + i) % n]; /* ends with h[j] itself */
            const bool ok = poly_insert(poly, k + 1, ins, n);
            free(ins);
            return ok;
        }
    }
    /* a bridge from the hole's rightmost vertex to the nearest visible polygon vertex */
    int m = 0;
    for (int j = 1; j < n; j++)
        if (v[h[j]].s > v[h[m]].s || (v[h[j]].s == v[h[m]].s && v[h[j]].t > v[h[m]].t))
            m = j;
    const int M = h[m];
    int best = -1;
    double best_d = 0;
    for (int k = 0; k < poly->n; k++) {
        const int P = poly->v[k];
        const double ds = v[M].s - v[P].s, dt = v[M].t - v[P].t;
        const double d = ds * ds + dt * dt;
        if (best >= 0 && d >= best_d)
            continue;
        const int prev = poly->v[(k + poly->n - 1) % poly->n], next = poly->v[(k + 1) % poly->n];
        if (!in_wedge(v, prev, P, next, ds, dt))
            continue;
        if (blocked(v, poly->v, poly->n, M, P) || blocked(v, h, n, M, P))
            continue;
        bool clear = true;
        for (int o = 0; o < other_count && clear; o++)
            clear = !blocked(v, others[o], other_n[o], M, P);
        if (!clear)
            continue;
        best = k;
        best_d = d;
    }
    if (best < 0)
        return true; /* no visible vertex (numerical trouble): leave the hole out */
    int *ins = malloc((size_t)(n + 2) * sizeof(int));
    if (!ins)
        return false;
    for (int i = 0; i <= n; i++)
        ins[i] = h[(m + i) % n]; /* M ... M */
    ins[n + 1] = poly->v[best];
    const bool ok = poly_insert(poly, best + 1, ins, n + 2);
    free(ins);
    return ok;
}

static bool point_in_triangle(const struct tess_vertex *a, const struct tess_vertex *b, const struct tess_vertex *c,
                              const struct tess_vertex *p)
{
    return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0;
}

/* Ear-clips a counter-clockwise, weakly simple polygon into 'tris'. */
static bool ear_clip(const struct tess_vertex *v, const struct poly *poly, struct vec *tris)
{
    int n = poly->n;
    if (n < 3)
        return true;
    int *nx = malloc((size_t)n * sizeof(int)), *pv = malloc((size_t)n * sizeof(int));
    if (!nx || !pv) {
        free(nx);
        free(pv);
        return false;
    }
    for (int i = 0; i < n; i++) {
        nx[i] = (i + 1) % n;
        pv[i] = (i + n - 1) % n;
    }
    int cur = 0, since_ear = 0;
    const int *id = poly->v;
    while (n > 2) {
        const int p = pv[cur], q = nx[cur];
        const double o = orient(&v[id[p]], &v[id[cur]], &v[id[q]]);
        bool ear = false, drop = false;
        if (id[p] == id[q] || id[p] == id[cur] || id[q] == id[cur]) {
            drop = true; /* degenerate corner */
        } else if (o == 0) {
            drop = true; /* collinear (or a spike): no area */
        } else if (o > 0) {
            ear = true;
            for (int k = nx[q]; k != p && ear; k = nx[k]) {
                const int x = id[k];
                if (x == id[p] || x == id[cur] || x == id[q])
                    continue;
                if (point_in_triangle(&v[id[p]], &v[id[cur]], &v[id[q]], &v[x]))
                    ear = false;
            }
        }
        if (!ear && !drop && since_ear > n) {
            /* no ear in a whole round (numerical trouble): clip a convex corner, or drop one */
            if (o > 0)
                ear = true;
            else if (since_ear > 2 * n)
                drop = true;
        }
        if (ear) {
            const int t[3] = { id[p], id[cur], id[q] };
            for (int k = 0; k < 3; k++)
                if (!vec_push(tris, &t[k])) {
                    free(nx);
                    free(pv);
                    return false;
                }
        }
        if (ear || drop) {
            nx[p] = q;
            pv[q] = p;
            n--;
            cur = p;
            since_ear = 0;
        } else {
            cur = q;
            since_ear++;
        }
    }
    free(nx);
    free(pv);
    return true;
}

/* ---- driver ---------------------------------------------------------------------------------- */

bool tess_compute_region(struct tess_vertex **verts, int *nverts, int *cap, const int *contour_start,
                         int contour_count, bool (*inside)(int winding, GLenum rule), GLenum rule,
                         bool want_triangles, tess_combine_fn combine, void *combine_ctx,
                         struct tess_result *out)
{
    memset(out, 0, sizeof(*out));
    struct region r = { verts, nverts, cap, combine, combine_ctx, 0, 0 };
    const int n_in = *nverts;
    bool ok = false;
    struct vec edges = VEC(struct edge), splits = VEC(struct split);
    struct vec loop_verts = VEC(int), loop_start = VEC(int), tris = VEC(int);
    struct dedge *bd = NULL;
    int *rep = malloc((size_t)(n_in ? n_in : 1) * sizeof(int));
    int *ids = malloc((size_t)(n_in ? n_in : 1) * sizeof(int));
    if (!rep || !ids) {
        free(ids);
        goto done;
    }
    for (int i = 0; i < n_in; i++)
        ids[i] = i;
    merge_coincident(&r, ids, n_in, rep);
    free(ids);
    for (int c = 0; c < contour_count; c++) {
        const int a = contour_start[c], b = contour_start[c + 1];
        for (int i = a; i < b; i++) {
            struct edge e = { rep[i], rep[i + 1 < b ? i + 1 : a], 1 };
            if (e.a != e.b && !vec_push(&edges, &e))
                goto done;
        }
    }
    canonical_edges(&edges);
    {
        double lo_s = INFINITY, hi_s = -INFINITY, lo_t = INFINITY, hi_t = -INFINITY;
        for (int i = 0; i < n_in; i++) {
            lo_s = fmin(lo_s, (*verts)[i].s); hi_s = fmax(hi_s, (*verts)[i].s);
            lo_t = fmin(lo_t, (*verts)[i].t); hi_t = fmax(hi_t, (*verts)[i].t);
        }
        r.eps = n_in ? 1e-10 * fmax(hi_s - lo_s, hi_t - lo_t) : 0;
    }
    for (int pass = 0; pass < 8; pass++) {
        const int first_new = *nverts;
        r.pass_first = first_new;
        const int found = find_splits(&r, &edges, &splits);
        if (found < 0)
            goto done;
        if (found == 0)
            break;
        if (!apply_splits(&edges, &splits) || !merge_new_vertices(&r, &edges, first_new))
            goto done;
        canonical_edges(&edges);
    }

    /* boundary edges, directed with the inside on the left */
    int nb = 0;
    bd = malloc((size_t)(edges.n ? edges.n : 1) * sizeof(*bd));
    if (!bd)
        goto done;
    for (int i = 0; i < edges.n; i++) {
        int wl, wr;
        edge_windings(*verts, &edges, i, &wl, &wr);
        const bool il = inside(wl, rule), ir = inside(wr, rule);
        if (il == ir)
            continue;
        const struct edge e = AT(edges, struct edge, i);
        bd[nb].from = il ? e.a : e.b;
        bd[nb].to = il ? e.b : e.a;
        nb++;
    }
    qsort(bd, (size_t)nb, sizeof(*bd), cmp_dedge);
    if (!trace_loops(*verts, bd, nb, &loop_verts, &loop_start))
        goto done;
    const int nloops = loop_start.n - 1;
    const struct tess_vertex *v = *verts;

    if (want_triangles && nloops > 0) {
        double *area = malloc((size_t)nloops * sizeof(double));
        int *owner = malloc((size_t)nloops * sizeof(int));
        const int **hl = malloc((size_t)nloops * sizeof(int *));
        int *hn = malloc((size_t)nloops * sizeof(int));
        if (!area || !owner || !hl || !hn) {
            free(area); free(owner); free(hl); free(hn);
            goto done;
        }
        const int *L = loop_verts.p, *S = loop_start.p;
        for (int l = 0; l < nloops; l++)
            area[l] = loop_area(v, L + S[l], S[l + 1] - S[l]);
        /* each hole belongs to the smallest outer loop containing it */
        for (int h = 0; h < nloops; h++) {
            owner[h] = -1;
            if (area[h] >= 0)
                continue;
            const int *hv = L + S[h];
            const double ms = 0.5 * (v[hv[0]].s + v[hv[1]].s), mt = 0.5 * (v[hv[0]].t + v[hv[1]].t);
            for (int o = 0; o < nloops; o++) {
                if (area[o] <= 0 || (owner[h] >= 0 && area[o] >= area[owner[h]]))
                    continue;
                if (loop_contains(v, L + S[o], S[o + 1] - S[o], ms, mt))
                    owner[h] = o;
            }
        }
        bool fine = true;
        for (int o = 0; o < nloops && fine; o++) {
            if (area[o] <= 0)
                continue;
            struct poly poly = { NULL, 0, 0 };
            fine = poly_insert(&poly, 0, L + S[o], S[o + 1] - S[o]);
            /* holes by decreasing rightmost s */
            int count = 0;
            for (int h = 0; h < nloops; h++)
                if (owner[h] == o) {
                    hl[count] = L + S[h];
                    hn[count] = S[h + 1] - S[h];
                    count++;
                }
            for (int i = 0; i < count && fine; i++) {
                int best = i;
                double best_s = -INFINITY;
                for (int j = i; j < count; j++) {
                    double ms = -INFINITY;
                    for (int k = 0; k < hn[j]; k++)
                        ms = fmax(ms, v[hl[j][k]].s);
                    if (ms > best_s) {
                        best_s = ms;
                        best = j;
                    }
                }
                const int *th = hl[i]; hl[i] = hl[best]; hl[best] = th;
                const int tn = hn[i]; hn[i] = hn[best]; hn[best] = tn;
                fine = join_hole(v, &poly, hl[i], hn[i], hl + i + 1, hn + i + 1, count - i - 1);
            }
            if (fine)
                fine = ear_clip(v, &poly, &tris);
            free(poly.v);
        }
        free(area); free(owner); free(hl); free(hn);
        if (!fine)
            goto done;
    }

    out->triangle_count = tris.n / 3;
    out->triangles = tris.p;
    tris.p = NULL;
    out->edge_boundary = malloc((size_t)(out->triangle_count ? out->triangle_count : 1) * 3 * sizeof(bool));
    if (!out->edge_boundary)
        goto done;
    for (int t = 0; t < out->triangle_count; t++)
        for (int k = 0; k < 3; k++)
            out->edge_boundary[3 * t + k] =
                is_boundary(bd, nb, out->triangles[3 * t + k], out->triangles[3 * t + (k + 1) % 3]);
    out->loop_vertices = loop_verts.p;
    out->loop_start = loop_start.p;
    out->loop_count = nloops;
    loop_verts.p = loop_start.p = NULL;
    ok = true;
done:
    free(rep);
    free(bd);
    free(edges.p);
    free(splits.p);
    free(loop_verts.p);
    free(loop_start.p);
    free(tris.p);
    if (!ok)
        tess_result_free(out);
    return ok;
}

void tess_result_free(struct tess_result *r)
{
    free(r->triangles);
    free(r->edge_boundary);
    free(r->loop_vertices);
    free(r->loop_start);
    memset(r, 0, sizeof(*r));
}
