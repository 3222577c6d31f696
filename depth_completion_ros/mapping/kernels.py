"""Numba kernels of the multi-resolution occupancy octree (supereight2 MultiresOFusion layout).

Storage is a set of flat arrays that the kernels grow by doubling and hand back:

- nodes: child (int32), mean (float32), weight (uint8). A node of scale s > BLOCK_SCALE (a cube of
  2^s voxels) is either a leaf whose value holds for its whole cube (child = -1) or the parent of
  8 contiguous nodes child..child+7 (octant = x | y << 1 | z << 2). A node of scale BLOCK_SCALE
  is a leaf or owns block `child`.
- blocks: offset (int64) into the cell arrays and scale (int8) s in 0..3: the block's 8^3 voxels
  stored as (8 >> s)^3 cells of 2^s voxels, the coarsest the sensor resolves there.
- cells: mean (int16, in steps of |l_min| / CELL_STEPS) and weight (uint8), cell (i, j, k) at
  offset + i + n * (j + n * k). Cells are most of the map, so their mean is fixed point: 3 bytes
  a cell instead of 5. l_min (every free sample) is exact and every fused mean keeps its sign;
  rounding (at most half a step, 6e-4 at the default l_min) leaves under 1e-5 of cells with the
  opposite sign after several scans.
  Means saturate at +-(2^15 - 1) steps, 8 |l_min|: only a predicted sigma below tau / 48 gets there.

The fused value is supereight's weighted mean with a weight cap; weight 0 means never observed
and the log-odds is mean * weight. counts = [nodes, blocks, cells] used followed by the same
three counts of garbage left by freeing subtrees and block refinement, which compact() reclaims,
and then the first group of 8 nodes that prune() freed (-1: none): the node_child of a freed
group's first node links to the next, and carve() splits into those groups before it grows the
arrays. A node that one frame splits and prune merges back (most of what a frame walks) then costs
no garbage, where it used to fill the node arrays and set off a compaction of the whole map nearly
every frame. The pool stays with the map (a few bytes a node) until a compaction drops it.

Integration is projective, in two phases as in supereight2: carve() walks the tree top-down
against a min/max pyramid of the image, frees whole nodes that lie in front of every surface
they project onto, splits the rest and lists the blocks near surfaces; update_blocks() then
applies the inverse sensor model to every cell of those blocks and can run on several threads
(each block is touched by one job only); release_blocks() turns blocks that no ray
changed, or left settled free, back into leaves; prune() then merges the children that agree,
so free space is stored as coarse as its surroundings allow.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .sensor_model import ramp_slope, sloped_sensor_model

ROOT_SCALE = 10  # a root cube is 2^10 voxels a side (66.6 m at 0.065 m); roots tile the world
BLOCK_SCALE = 3  # 8^3 voxel blocks
CELL_STEPS = 1 << 12  # fixed-point steps of a cell mean per |l_min|
SETTLED_FREE = 1  # free cells are summarised coarse once the least free holds a whole free sample (l_min)
PINHOLE = 0
SPHERICAL = 1
_HALF_DIAGONAL = math.sqrt(3.0) / 2.0


@njit(cache=True, nogil=True)
def grown(arr, needed):
    """`arr` itself if it holds `needed` entries, else a copy with at least double the capacity."""
    n = arr.shape[0]
    if needed <= n:
        return arr
    out = np.empty(max(needed, 2 * n, 1024), arr.dtype)
    out[:n] = arr
    return out


@njit(cache=True, nogil=True, inline="always")
def _push_children(st_node, st_scale, st_corner, top, first_child, scale, x0, y0, z0, half):
    """Push the 8 children of a node (children first_child.., one scale finer) on a traversal stack."""
    for o in range(8):
        st_node[top] = first_child + o
        st_scale[top] = scale - 1
        st_corner[top, 0] = x0 + (o & 1) * half
        st_corner[top, 1] = y0 + ((o >> 1) & 1) * half
        st_corner[top, 2] = z0 + ((o >> 2) & 1) * half
        top += 1
    return top


@njit(cache=True, nogil=True, inline="always")
def _fuse(mean, weight, i, value, cap):
    w = np.float32(weight[i])
    mean[i] = (mean[i] * w + value) / (w + np.float32(1.0))
    if weight[i] < cap:
        weight[i] += 1


@njit(cache=True, nogil=True, inline="always")
def encode_mean(value, l_min):
    """A log-odds mean as int16 steps, rounded away from zero so its sign survives, saturating."""
    q = value * (CELL_STEPS / -l_min)
    q = max(math.floor(abs(q) + 0.5), 1.0) if q != 0.0 else 0.0
    return np.int16(math.copysign(min(q, 32767.0), value))


@njit(cache=True, nogil=True, inline="always")
def decode_mean(step, l_min):
    """The float32 mean that a cell's int16 steps stand for."""
    return np.float32(step * (-l_min / CELL_STEPS))


@njit(cache=True, nogil=True, inline="always")
def _fuse_cell(mean, weight, i, value, cap, l_min):
    """_fuse for a fixed-point cell."""
    w = weight[i]
    mean[i] = encode_mean((decode_mean(mean[i], l_min) * np.float64(w) + value) / (w + 1.0), l_min)
    if w < cap:
        weight[i] = w + 1


@njit(cache=True, nogil=True, inline="always")
def _ceil_log2(n):
    k = 0
    while (1 << k) < n:
        k += 1
    return k


@njit(cache=True, nogil=True, inline="always")
def _ring_of(sin_edges, s):
    """Row whose elevation band holds sin(elevation) s; sin_edges descend from the top edge."""
    lo = 0
    hi = sin_edges.shape[0] - 2
    while lo < hi:
        mid = (lo + hi) >> 1
        if sin_edges[mid + 1] <= s:
            hi = mid
        else:
            lo = mid + 1
    return lo


@njit(cache=True, nogil=True, inline="always")
def _azimuth_turns(x, y):
    """(pi - atan2(y, x)) / (2 pi) in [0, 1] in float32: a polynomial atan (error < 2e-5 rad), 3x
    faster than libm, in selects with no branch so that a loop of them vectorises."""
    ax = abs(x)
    ay = abs(y)
    big = max(ax, ay)
    t = min(ax, ay) / (big if big > 0.0 else np.float32(1.0))
    t2 = t * t
    a = t * (np.float32(0.99986600) + t2 * (np.float32(-0.33029950) + t2 * (np.float32(0.18014100) + t2 * (
        np.float32(-0.08513300) + t2 * np.float32(0.02083510)))))
    a = np.float32(0.5 * math.pi) - a if ay > ax else a
    a = np.float32(math.pi) - a if x < 0.0 else a
    a = -a if y < 0.0 else a
    return (np.float32(math.pi) - a) * np.float32(0.5 / math.pi)


@njit(cache=True, nogil=True)
def build_pyramid(measurement, tau, free_end, height, width):
    """Anisotropic pooling pyramid of the per-pixel front (min) and back (max) bounds: a pixel's
    front is its free end, everything nearer in its cell certainly free, and its back measurement +
    tau, nothing farther updated (sensor_model.PixelModel); both -inf for a pixel without a ray.

    Level (kr, kc) pools tiles of 2^kr rows by 2^kc columns of the image padded to powers of two
    (padding is neutral: +inf front, -inf back).
    """
    lr = _ceil_log2(height)
    lc = _ceil_log2(width)
    hp = 1 << lr
    wp = 1 << lc
    offsets = np.empty((lr + 1, lc + 1), np.int64)
    total = 0
    for kr in range(lr + 1):
        for kc in range(lc + 1):
            offsets[kr, kc] = total
            total += (hp >> kr) * (wp >> kc)
    fp = np.empty(total, np.float32)
    bp = np.empty(total, np.float32)
    for r in range(hp):
        for c in range(wp):
            i = r * wp + c
            if r < height and c < width:
                j = r * width + c
                ray = measurement[j] == measurement[j]
                fp[i] = free_end[j] if ray else -np.inf
                bp[i] = measurement[j] + tau[j] if ray else -np.inf
            else:
                fp[i] = np.inf
                bp[i] = -np.inf
    for kr in range(lr + 1):
        if kr > 0:
            src = offsets[kr - 1, 0]
            dst = offsets[kr, 0]
            for r in range(hp >> kr):
                for c in range(wp):
                    a = src + 2 * r * wp + c
                    fp[dst + r * wp + c] = min(fp[a], fp[a + wp])
                    bp[dst + r * wp + c] = max(bp[a], bp[a + wp])
        for kc in range(1, lc + 1):
            src = offsets[kr, kc - 1]
            dst = offsets[kr, kc]
            w_src = wp >> (kc - 1)
            w_dst = wp >> kc
            for r in range(hp >> kr):
                for c in range(w_dst):
                    a = src + r * w_src + 2 * c
                    fp[dst + r * w_dst + c] = min(fp[a], fp[a + 1])
                    bp[dst + r * w_dst + c] = max(bp[a], bp[a + 1])
    return fp, bp, offsets


@njit(cache=True, nogil=True, inline="always")
def _pool(fp, bp, offsets, r0, r1, c0, c1, m_lo, m_hi):
    """Conservative (min front, max back) over pixel rows r0..r1 and columns c0..c1.

    Reads the level whose tiles are an eighth of the extent or less, so the pooled area exceeds
    the rectangle by under 25% per side and few nodes are split needlessly. Stops early once the
    node [m_lo, m_hi] is known to be neither wholly free (front <= m_hi) nor wholly behind
    (back > m_lo): it will be split whatever the other tiles hold.
    """
    kr = max(_ceil_log2(r1 - r0 + 1) - 3, 0)
    kc = max(_ceil_log2(c1 - c0 + 1) - 3, 0)
    w = (1 << (offsets.shape[1] - 1)) >> kc
    base = offsets[kr, kc]
    fmin = np.inf
    bmax = -np.inf
    for tr in range(r0 >> kr, (r1 >> kr) + 1):
        for tc in range(c0 >> kc, (c1 >> kc) + 1):
            i = base + tr * w + tc
            fmin = min(fmin, fp[i])
            bmax = max(bmax, bp[i])
        if fmin <= m_hi and bmax > m_lo:
            break
    return fmin, bmax


@njit(cache=True, nogil=True, inline="always")
def _sine_span(sin_el, cos_el, sin_a):
    """sin(el - alpha) and sin(el + alpha): the elevations a sphere of angular radius alpha around
    elevation el spans, by the angle-sum identities (no inverse trigonometry). A span past a pole
    (its cosine below 0) reaches -1 or 1, beyond every lidar row."""
    sin_el = min(max(sin_el, -1.0), 1.0)
    cos_a = math.sqrt(1.0 - sin_a * sin_a)
    sin_lo = sin_el * cos_a - cos_el * sin_a
    sin_hi = sin_el * cos_a + cos_el * sin_a
    return (sin_lo if cos_el * cos_a + sin_el * sin_a >= 0.0 else -1.0,
            sin_hi if cos_el * cos_a - sin_el * sin_a >= 0.0 else 1.0)


@njit(cache=True, nogil=True, inline="always")
def _footprint(kind, sp, sin_edges, fp, bp, offsets, x, y, z, radius):
    """Measurement interval of a node's bounding sphere and the pooled bounds of its pixels.

    Returns (m_lo, m_hi, front, back): the node is entirely in front of every surface it sees
    when m_hi < front, and entirely behind them (or sees no ray) when m_lo >= back. front is
    -inf when part of the sphere lies outside the image, so such nodes are never freed whole.
    """
    width = np.int64(sp[0])
    height = np.int64(sp[1])
    if kind == PINHOLE:
        z_lo = z - radius
        z_hi = z + radius
        if z_hi <= 0.0:
            return z_lo, z_hi, np.inf, -np.inf
        partial = False
        if z_lo <= 1e-6:
            # The sphere reaches behind the image plane: it sees pixels only if it reaches inside
            # all four side planes of the frustum (through the optical centre and the image edges).
            fx, fy, cx, cy = sp[3], sp[4], sp[5], sp[6]
            for a, b, c in ((fx, 0.0, cx + 0.5), (-fx, 0.0, width - 0.5 - cx), (0.0, fy, cy + 0.5),
                            (0.0, -fy, height - 0.5 - cy)):
                if a * x + b * y + c * z < -radius * math.sqrt(a * a + b * b + c * c):
                    return z_lo, z_hi, np.inf, -np.inf
            r0, r1, c0, c1 = 0, height - 1, 0, width - 1
            partial = True
        else:
            fx, fy, cx, cy = sp[3], sp[4], sp[5], sp[6]
            u_lo = fx * min((x - radius) / z_lo, (x - radius) / z_hi) + cx
            u_hi = fx * max((x + radius) / z_lo, (x + radius) / z_hi) + cx
            v_lo = fy * min((y - radius) / z_lo, (y - radius) / z_hi) + cy
            v_hi = fy * max((y + radius) / z_lo, (y + radius) / z_hi) + cy
            c0 = np.int64(math.floor(u_lo + 0.5))
            c1 = np.int64(math.floor(u_hi + 0.5))
            r0 = np.int64(math.floor(v_lo + 0.5))
            r1 = np.int64(math.floor(v_hi + 0.5))
            if c1 < 0 or c0 >= width or r1 < 0 or r0 >= height:
                return z_lo, z_hi, np.inf, -np.inf
            if c0 < 0 or r0 < 0 or c1 >= width or r1 >= height:
                partial = True
                c0, r0 = max(c0, 0), max(r0, 0)
                c1, r1 = min(c1, width - 1), min(r1, height - 1)
        fmin, bmax = _pool(fp, bp, offsets, r0, r1, c0, c1, z_lo, z_hi)
        return z_lo, z_hi, (-np.inf if partial else fmin), bmax

    d = math.sqrt(x * x + y * y + z * z)
    m_lo = max(d - radius, 0.0)
    m_hi = d + radius
    if d <= radius:
        fmin, bmax = _pool(fp, bp, offsets, 0, height - 1, 0, width - 1, m_lo, m_hi)
        return m_lo, m_hi, -np.inf, bmax
    sin_top = sin_edges[0]
    sin_bottom = sin_edges[sin_edges.shape[0] - 1]
    sin_a = radius / d
    cos_el = math.sqrt(x * x + y * y) / d
    sin_lo, sin_hi = _sine_span(z / d, cos_el, sin_a)
    if sin_lo > sin_top or sin_hi < sin_bottom:
        return m_lo, m_hi, np.inf, -np.inf
    partial = sin_hi > sin_top or sin_lo < sin_bottom
    r0 = _ring_of(sin_edges, min(sin_hi, sin_top))
    r1 = _ring_of(sin_edges, max(sin_lo, sin_bottom))
    full = sin_a >= cos_el
    cf = np.int64(0)
    cl = width - 1
    if not full:
        beta = math.asin(sin_a / cos_el)
        az = math.atan2(y, x)
        scale = width / (2.0 * math.pi)
        cf = np.int64(math.floor((math.pi - az - beta) * scale))
        cl = np.int64(math.floor((math.pi - az + beta) * scale))
        full = cl - cf + 1 >= width
    if full:
        fmin, bmax = _pool(fp, bp, offsets, r0, r1, 0, width - 1, m_lo, m_hi)
    else:
        cf %= width
        cl %= width
        if cf <= cl:
            fmin, bmax = _pool(fp, bp, offsets, r0, r1, cf, cl, m_lo, m_hi)
        else:
            f1, b1 = _pool(fp, bp, offsets, r0, r1, cf, width - 1, m_lo, m_hi)
            f2, b2 = _pool(fp, bp, offsets, r0, r1, 0, cl, m_lo, m_hi)
            fmin, bmax = min(f1, f2), max(b1, b2)
    return m_lo, m_hi, (-np.inf if partial else fmin), bmax


@njit(cache=True, nogil=True, inline="always")
def _integration_scale(distance, pixel_angle, resolution):
    """Cell scale (0..BLOCK_SCALE) nearest to one pixel's footprint (supereight2's 1.5 / 3 / 6 steps)."""
    ratio = distance * pixel_angle / resolution
    s = 0
    while s < BLOCK_SCALE and ratio >= 1.5 * (1 << s):
        s += 1
    return s


@njit(cache=True, nogil=True)
def _free_subtree(node_child, node_mean, node_weight, block_offset, block_scale, cell_mean, cell_weight,
                  counts, n, s, l_min, cap):
    """Fuse l_min into every leaf and cell under node n, which lies wholly in front of the surface and
    has children (carve fuses a leaf itself).

    Then prune: when everything under n is free, n becomes one leaf holding the least free
    (largest log-odds) of its former leaves, a conservative summary.
    """
    stack_node = np.empty(8 * (s - BLOCK_SCALE + 1) + 1, np.int64)
    stack_scale = np.empty_like(stack_node)
    stack_node[0] = n
    stack_scale[0] = s
    top = 1
    all_free = True
    best = -np.inf
    best_mean = np.float32(0.0)
    best_weight = np.uint8(0)
    n_nodes = 0
    n_blocks = 0
    n_cells = 0
    while top > 0:
        top -= 1
        m = stack_node[top]
        sm = stack_scale[top]
        c = node_child[m]
        if c < 0:
            _fuse(node_mean, node_weight, m, l_min, cap)
            value = node_mean[m] * node_weight[m]
            if value >= 0.0:
                all_free = False
            if value > best:
                best, best_mean, best_weight = value, node_mean[m], node_weight[m]
        elif sm == BLOCK_SCALE:
            off = block_offset[c]
            ncell = (8 >> block_scale[c]) ** 3
            for i in range(off, off + ncell):
                _fuse_cell(cell_mean, cell_weight, i, l_min, cap, l_min)
                mean = decode_mean(cell_mean[i], l_min)
                value = mean * cell_weight[i]
                if value >= 0.0:
                    all_free = False
                if value > best:
                    best, best_mean, best_weight = value, mean, cell_weight[i]
            n_blocks += 1
            n_cells += ncell
        else:
            for o in range(8):
                stack_node[top] = c + o
                stack_scale[top] = sm - 1
                top += 1
            n_nodes += 8
    if all_free:
        node_child[n] = -1
        node_mean[n] = best_mean
        node_weight[n] = best_weight
        counts[3] += n_nodes
        counts[4] += n_blocks
        counts[5] += n_cells


@njit(cache=True, nogil=True)
def carve(node_child, node_mean, node_weight, block_offset, block_scale, cell_mean, cell_weight, counts,
          roots, root_corners, kind, sp, sin_edges, T_sw, resolution, fp, bp, offsets,
          l_min, cap):
    """Phase 1 of an integration: free what is wholly in front, split, allocate and list near-surface blocks.

    Returns the (possibly reallocated) storage arrays followed by the jobs for update_blocks():
    block ids, their nodes and their min-corner voxel coordinates (N x 3). Jobs come in
    allocation order: blocks and cells allocated by this call have increasing ids and offsets.
    Last come the parents it walked into, in the order it reached them (each before its
    descendants): the only nodes whose children this frame can change, for prune().
    """
    R = T_sw[:3, :3]
    t = T_sw[:3, 3]
    depth = roots.shape[0] + 8 * (ROOT_SCALE - BLOCK_SCALE + 1)
    st_node = np.empty(depth, np.int64)
    st_scale = np.empty(depth, np.int64)
    st_corner = np.empty((depth, 3), np.int64)
    jobs = np.empty(1024, np.int64)
    job_node = np.empty(1024, np.int64)
    job_corner = np.empty((1024, 3), np.int64)
    n_jobs = 0
    parents = np.empty(1024, np.int64)
    n_parents = 0
    top = 0
    for k in range(roots.shape[0]):
        st_node[top] = roots[k]
        st_scale[top] = ROOT_SCALE
        st_corner[top] = root_corners[k]
        top += 1
    while top > 0:
        top -= 1
        n = st_node[top]
        s = st_scale[top]
        x0, y0, z0 = st_corner[top, 0], st_corner[top, 1], st_corner[top, 2]
        size = 1 << s
        wx = (x0 + 0.5 * size) * resolution
        wy = (y0 + 0.5 * size) * resolution
        wz = (z0 + 0.5 * size) * resolution
        px = R[0, 0] * wx + R[0, 1] * wy + R[0, 2] * wz + t[0]
        py = R[1, 0] * wx + R[1, 1] * wy + R[1, 2] * wz + t[1]
        pz = R[2, 0] * wx + R[2, 1] * wy + R[2, 2] * wz + t[2]
        m_lo, m_hi, front, back = _footprint(kind, sp, sin_edges, fp, bp, offsets, px, py, pz,
                                             size * resolution * _HALF_DIAGONAL)
        if m_lo >= back:
            continue
        if m_hi < front:
            # Most nodes freed whole are leaves, fused here: a call passes eight arrays, each reference
            # counted with an atomic instruction (with the kernels' other counted references, 11-13 % of
            # a fusion's CPU in perf, on one thread).
            if node_child[n] < 0:
                _fuse(node_mean, node_weight, n, l_min, cap)
            else:
                _free_subtree(node_child, node_mean, node_weight, block_offset, block_scale, cell_mean, cell_weight,
                              counts, n, s, l_min, cap)
            continue
        if s > BLOCK_SCALE:
            c = node_child[n]
            if c < 0:
                if counts[6] >= 0:  # a group that pruning freed
                    c = counts[6]
                    counts[6] = node_child[c]
                else:
                    c = counts[0]
                    node_child = grown(node_child, c + 8)
                    node_mean = grown(node_mean, c + 8)
                    node_weight = grown(node_weight, c + 8)
                    counts[0] = c + 8
                for o in range(8):
                    node_child[c + o] = -1
                    node_mean[c + o] = node_mean[n]
                    node_weight[c + o] = node_weight[n]
                node_child[n] = c
            parents = grown(parents, n_parents + 1)
            parents[n_parents] = n
            n_parents += 1
            top = _push_children(st_node, st_scale, st_corner, top, c, s, x0, y0, z0, size >> 1)
            continue
        si = _integration_scale(math.sqrt(px * px + py * py + pz * pz), sp[2], resolution)
        b = node_child[n]
        if b < 0 or block_scale[b] > si:
            n_new = 8 >> si
            off = counts[2]
            cell_mean = grown(cell_mean, off + n_new ** 3)
            cell_weight = grown(cell_weight, off + n_new ** 3)
            if b < 0:
                cell_mean[off:off + n_new ** 3] = encode_mean(node_mean[n], l_min)
                cell_weight[off:off + n_new ** 3] = node_weight[n]
                b = counts[1]
                block_offset = grown(block_offset, b + 1)
                block_scale = grown(block_scale, b + 1)
                node_child[n] = b
                counts[1] = b + 1
            else:
                old_s = block_scale[b]
                n_old = 8 >> old_s
                shift = old_s - si
                src = block_offset[b]
                i = off
                for kk in range(n_new):
                    for jj in range(n_new):
                        for ii in range(n_new):
                            o = src + (ii >> shift) + n_old * ((jj >> shift) + n_old * (kk >> shift))
                            cell_mean[i] = cell_mean[o]
                            cell_weight[i] = cell_weight[o]
                            i += 1
                counts[5] += n_old ** 3
            block_offset[b] = off
            block_scale[b] = si
            counts[2] = off + n_new ** 3
        jobs = grown(jobs, n_jobs + 1)
        job_node = grown(job_node, n_jobs + 1)
        if job_corner.shape[0] < jobs.shape[0]:
            bigger = np.empty((jobs.shape[0], 3), np.int64)
            bigger[:n_jobs] = job_corner[:n_jobs]
            job_corner = bigger
        jobs[n_jobs] = b
        job_node[n_jobs] = n
        job_corner[n_jobs, 0] = x0
        job_corner[n_jobs, 1] = y0
        job_corner[n_jobs, 2] = z0
        n_jobs += 1
    return (node_child, node_mean, node_weight, block_offset, block_scale, cell_mean, cell_weight,
            jobs[:n_jobs], job_node[:n_jobs], job_corner[:n_jobs], parents[:n_parents])


@njit(cache=True, nogil=True, error_model="numpy")
def update_blocks(jobs, job_corner, lo, hi, block_offset, block_scale, cell_mean, cell_weight,
                  kind, sp, sin_edges, T_sw, resolution, rays, l_min, cap, row_rays, touched):
    """Phase 2: the inverse sensor model at the centre of every cell of blocks jobs[lo:hi].

    sp = [width, height, pixel angle, fx, fy, cx, cy] for a pinhole or [width, height, pixel
    angle] for a spherical lidar, whose rows are bounded by sin_edges
    (descending). row_rays[r] is 0 for a row without a ray (a dropped lidar ring). rays is
    pixel_rays() of the image.

    Each block goes in passes, the first ones vectorised in float32: every cell centre is
    projected, the cells whose pixel casts a ray are listed, and only those are updated. A 16-beam
    scan stored as 64 rings lists one cell in four, and a block is tested only against the rows
    its cells can reach. Cell centres are offsets from the block's first (the same for every
    block of a scale, in the sensor's frame). touched[j] is set to 1 where a ray updated a cell of
    job j (release_blocks reads it). Returns how many cells a ray updated.
    """
    rot = (T_sw[0, 0], T_sw[0, 1], T_sw[0, 2], T_sw[1, 0], T_sw[1, 1], T_sw[1, 2], T_sw[2, 0], T_sw[2, 1],
           T_sw[2, 2])
    scratch = np.empty((4, 512), np.float32)
    cells = np.empty(512, np.int64)
    pixels = np.empty(512, np.int64)
    ranges = np.empty(512)
    bands = _ray_bands(row_rays, sin_edges) if kind == SPHERICAL else np.empty((0, 3))
    picked = np.empty_like(bands)
    cell_offsets = _cell_offsets(rot, resolution)
    inverse_counts = 1.0 / np.arange(1.0, 257.0)
    updated = 0
    for j in range(lo, hi):
        b = jobs[j]
        s = block_scale[b]
        wx = (job_corner[j, 0] + 0.5 * (1 << s)) * resolution
        wy = (job_corner[j, 1] + 0.5 * (1 << s)) * resolution
        wz = (job_corner[j, 2] + 0.5 * (1 << s)) * resolution
        origin = (T_sw[0, 0] * wx + T_sw[0, 1] * wy + T_sw[0, 2] * wz + T_sw[0, 3],
                  T_sw[1, 0] * wx + T_sw[1, 1] * wy + T_sw[1, 2] * wz + T_sw[1, 3],
                  T_sw[2, 0] * wx + T_sw[2, 1] * wy + T_sw[2, 2] * wz + T_sw[2, 3])
        step = (1 << s) * resolution
        if kind == PINHOLE:
            count = _pinhole_cells(cell_offsets, s, origin, sp, row_rays, scratch, cells, pixels, ranges)
            count = _in_front_of_band_end(count, cells, pixels, ranges, rays)
        else:
            n_picked = _bands_in_view(bands, picked, s, origin, rot, step)
            if n_picked == 0:
                continue
            count = _spherical_cells(cell_offsets, s, origin, sp, picked, n_picked, scratch, cells, pixels, ranges)
        off = block_offset[b]
        in_block = 0
        for k in range(count):
            in_block += _update_cell(cell_mean, cell_weight, off + cells[k], ranges[k], rays, pixels[k], l_min, cap,
                                     inverse_counts)
        touched[j] = in_block > 0
        updated += in_block
    return updated


@njit(cache=True, nogil=True, inline="always")
def _in_front_of_band_end(count, cells, pixels, ranges, rays):
    """Keep of the listed cells those in front of their pixel's band end (measurement + tau; none where
    the pixel casts no ray), the cells _update_cell can change, packed in order without a branch.
    Of a completed view's cells only about a third are: its untrusted pixels cast no ray, and
    most of a block straddling a surface lies behind it (its update took 19 % less CPU so, on a
    held-out bag's views on the AMD EPYC). A lidar scan's listed cells mostly are, so scans skip
    the pass. Returns how many."""
    kept = 0
    for k in range(count):
        pix = pixels[k]
        m = ranges[k]
        cells[kept] = cells[k]
        pixels[kept] = pix
        ranges[kept] = m
        kept += np.int64(m - rays[pix, 0] < rays[pix, 1])  # the test _update_cell makes first; False for NaN
    return kept


@njit(cache=True, nogil=True, inline="always")
def _pinhole_cells(offsets, s, origin, sp, row_rays, scratch, cells, pixels, ranges):
    """List the block's cells whose centre projects into a pixel (pixel centres at integer
    coordinates) of a row with rays, with their pixel and depth z: every cell projected in one
    vectorised float32 pass (8 lanes; 1e-4 of a pixel at 800), then the listed ones one by one."""
    width = np.float32(sp[0])
    height = np.float32(sp[1])
    fx, fy = np.float32(sp[3]), np.float32(sp[4])
    cx, cy = np.float32(sp[5] + 0.5), np.float32(sp[6] + 0.5)
    ox, oy, oz = np.float32(origin[0]), np.float32(origin[1]), np.float32(origin[2])
    ncell = (8 >> s) ** 3
    for c in range(ncell):  # scratch rows: depth z, column, row
        x = ox + offsets[s, 0, c]
        y = oy + offsets[s, 1, c]
        z = oz + offsets[s, 2, c]
        scratch[0, c] = z
        uc = np.floor(fx * x / z + cx)
        vc = np.floor(fy * y / z + cy)
        inside = (z > 0.0) & (uc >= 0.0) & (uc < width) & (vc >= 0.0) & (vc < height)
        scratch[1, c] = uc if inside else np.float32(0.0)
        scratch[2, c] = vc if inside else np.float32(-1.0)
    count = 0
    for c in range(ncell):
        row = np.int64(scratch[2, c])
        cells[count] = c
        count += np.int64((row >= 0) & (row_rays[max(row, 0)] != 0))
    for k in range(count):
        c = cells[k]
        ranges[k] = scratch[0, c]
        pixels[k] = np.int64(scratch[2, c]) * np.int64(width) + np.int64(scratch[1, c])
    return count


@njit(cache=True, nogil=True)
def _cell_offsets(rot, resolution):
    """For each block scale s, every cell centre's offset from the block's first cell centre in the
    sensor frame (tables[s, axis, cell] for its (8 >> s)^3 cells, x fastest): a scan's rotation is
    the same for all blocks, and AVX2 has no vector int64-to-double conversion to compute them per
    cell. One array read by index, as the scratch rows are: a table taken from a list, or a row as
    an array of its own, is a reference numba counts with an atomic instruction."""
    tables = np.zeros((BLOCK_SCALE + 1, 3, 512), np.float32)
    for s in range(BLOCK_SCALE + 1):
        n = 8 >> s
        step = (1 << s) * resolution
        for c in range(n ** 3):
            ii, jj, kk = c % n, (c // n) % n, c // (n * n)
            for a in range(3):
                tables[s, a, c] = step * (rot[3 * a] * ii + rot[3 * a + 1] * jj + rot[3 * a + 2] * kk)
    return tables


@njit(cache=True, nogil=True)
def _ray_bands(row_rays, sin_edges):
    """One band per lidar row with rays: [row, sin(elevation) at its bottom edge and at its top
    edge]. A row holds the sines from its bottom edge up to its top edge, open there, except the
    top row's, which the image closes (what _ring_of finds)."""
    rows = np.flatnonzero(row_rays)
    bands = np.empty((rows.shape[0], 3))
    for k in range(rows.shape[0]):
        bands[k, 0] = rows[k]
        bands[k, 1] = sin_edges[rows[k] + 1]
        bands[k, 2] = sin_edges[rows[k]] if rows[k] > 0 else np.nextafter(sin_edges[0], np.inf)
    return bands


@njit(cache=True, nogil=True, inline="always")
def _bands_in_view(bands, picked, s, origin, rot, step):
    """Copy to `picked` the bands that the sphere around the block's cell centres may reach
    (all of them when it holds the sensor). Returns how many."""
    half = 0.5 * ((8 >> s) - 1)
    cx = origin[0] + step * half * (rot[0] + rot[1] + rot[2])
    cy = origin[1] + step * half * (rot[3] + rot[4] + rot[5])
    cz = origin[2] + step * half * (rot[6] + rot[7] + rot[8])
    d = math.sqrt(cx * cx + cy * cy + cz * cz)
    radius = step * half * math.sqrt(3.0) * (1.0 + 1e-9) + 1e-9
    s_lo, s_hi = _sine_span(cz / d, math.sqrt(cx * cx + cy * cy) / d, radius / d) if d > radius else (-1.0, 1.0)
    n = 0
    for k in range(bands.shape[0]):
        if bands[k, 1] <= s_hi and bands[k, 2] >= s_lo:
            picked[n] = bands[k]
            n += 1
    return n


@njit(cache=True, nogil=True, inline="always")
def _spherical_cells(offsets, s, origin, sp, bands, n_bands, scratch, cells, pixels, ranges):
    """List the block's cells whose centre falls in the band of a lidar row with rays, with their
    pixel and range. Every cell's range, sine of elevation and azimuth column come first, in one
    vectorised float32 pass (8 lanes; far finer than a pixel: 1e-7 of a range, 2e-4 of a column
    at 2048), then one vectorised test per band that the block may reach; only the listed cells
    go on, one by one."""
    width = np.int64(sp[0])
    columns = np.float32(sp[0])
    ox, oy, oz = np.float32(origin[0]), np.float32(origin[1]), np.float32(origin[2])
    ncell = (8 >> s) ** 3
    for c in range(ncell):  # scratch rows: range, sine of elevation, column, band
        x = ox + offsets[s, 0, c]
        y = oy + offsets[s, 1, c]
        z = oz + offsets[s, 2, c]
        m = math.sqrt(x * x + y * y + z * z)
        scratch[0, c] = m
        scratch[1, c] = z / m  # NaN for a cell at the sensor's centre: in no band
        scratch[2, c] = np.floor(_azimuth_turns(x, y) * columns)
        scratch[3, c] = -1.0
    for k in range(n_bands):
        row, bottom, top = np.float32(bands[k, 0]), np.float32(bands[k, 1]), np.float32(bands[k, 2])
        for c in range(ncell):
            scratch[3, c] = row if (scratch[1, c] >= bottom) & (scratch[1, c] < top) else scratch[3, c]
    count = 0
    for c in range(ncell):
        cells[count] = c
        count += np.int64(scratch[3, c] >= 0.0)
    for k in range(count):
        c = cells[k]
        ranges[k] = scratch[0, c]
        col = np.int64(scratch[2, c])
        pixels[k] = np.int64(scratch[3, c]) * width + (col - width if col >= width else col)
    return count


@njit(cache=True, nogil=True)
def pixel_rays(measurement, sigma, tau, free_end, l_min):
    """What update_blocks reads of each pixel, side by side (one cache line where four arrays
    took four): its measurement (NaN: no ray), surface thickness, ramp slope and free end, float32,
    16 bytes a pixel so that no pixel straddles two cache lines."""
    rays = np.empty((measurement.shape[0], 4), np.float32)
    for i in range(measurement.shape[0]):
        rays[i, 0] = measurement[i]
        rays[i, 1] = tau[i]
        rays[i, 2] = ramp_slope(sigma[i], l_min)
        rays[i, 3] = free_end[i]
    return rays


@njit(cache=True, nogil=True, inline="always")
def _update_cell(cell_mean, cell_weight, i, m, rays, pix, l_min, cap, inverse_counts):
    """Fuse the inverse sensor model of pixel pix into cell i, m along the pixel's ray. The fused
    value is computed wherever the cell lies on the ray and stored only in front of the band's
    end and, where it would be free, in front of the pixel's free end (sensor_model.PixelModel),
    so the choice is a select, not a mispredicted branch. inverse_counts[w] = 1 / (w + 1).
    Returns 1 if it stored, else 0."""
    delta = m - rays[pix, 0]
    thickness = rays[pix, 1]
    w = cell_weight[i]
    sample = sloped_sensor_model(delta, np.float64(rays[pix, 2]), np.float64(thickness), l_min)
    fused = encode_mean((decode_mean(cell_mean[i], l_min) * np.float64(w) + sample) * inverse_counts[w], l_min)
    update = (delta < thickness) & ((m < rays[pix, 3]) | (sample > l_min))  # False for NaN: no ray
    cell_mean[i] = fused if update else cell_mean[i]
    cell_weight[i] = min(w + 1, cap) if update else w
    return np.int64(update)


@njit(cache=True, nogil=True, inline="always")
def _unsettled(cell_mean, cell_weight, i):
    """Whether cell i is not settled free: its mean times its weight above SETTLED_FREE * l_min."""
    return cell_mean[i] * np.int64(cell_weight[i]) > -SETTLED_FREE * CELL_STEPS


@njit(cache=True, nogil=True, inline="always")
def _corners_mixed(cell_mean, cell_weight, off, n):
    """Whether the block's eight corner cells already show it to be neither uniform nor all settled free
    (release_blocks' two tests), so it stays a block whatever its other cells hold."""
    last = n - 1
    differ = False
    unsettled = False
    for kk in (0, last):
        for jj in (0, last):
            for ii in (0, last):
                i = off + ii + n * (jj + n * kk)
                differ |= cell_weight[i] != cell_weight[off] or cell_mean[i] != cell_mean[off]
                unsettled |= _unsettled(cell_mean, cell_weight, i)
    return differ and unsettled


@njit(cache=True, nogil=True)
def release_blocks(jobs, job_node, touched, node_child, node_mean, node_weight, block_offset, block_scale, cell_mean,
                   cell_weight, counts, first_block, first_cell, l_min):
    """Phase 3: turn this frame's blocks back into leaves where the cells no longer need storing.

    A block whose cells all hold one value becomes a leaf of that value (lossless): the
    conservative node test lists some blocks in which no cell centre sees a ray in front of its
    surface, and they stay all unknown or all the value of the leaf they were split from. A
    block whose cells are all settled free (at most SETTLED_FREE * l_min) becomes one leaf
    holding the least free of them, the conservative summary _free_subtree keeps too; the
    threshold keeps cells in the ramp in front of a surface, which a few rays can still flip. Blocks and cells allocated in this frame (ids >=
    first_block, offsets >= first_cell, in job order) are packed down over the gaps, so they leave
    no garbage. A block split from a leaf in this frame that no ray touched (`touched`, from
    update_blocks) still holds that leaf's value in every cell, so it goes back unread: a quarter
    of a scan's jobs and a third of a completed view's, which took release 16-18 % and 33 % less
    CPU on the AMD EPYC, with the same leaves. A block whose eight corner cells already differ and
    hold one not settled free stays a block unread too (_corners_mixed): most of a 16-beam scan's
    blocks hold a ring's free slice beside the unknown between two kept rings (release took 8.6 ->
    7.1 ms a scan and 2.7 -> 2.3 ms a completed view on the held-out bag, with the same leaves).
    """
    write_block = first_block
    write_cell = first_cell
    for j in range(jobs.shape[0]):
        b = jobs[j]
        n = job_node[j]
        off = block_offset[b]
        ncell = (8 >> block_scale[b]) ** 3
        uniform = True
        all_free = True
        least = off
        unread = b >= first_block and touched[j] == 0  # split from a leaf this frame: its value throughout
        mixed = not unread and _corners_mixed(cell_mean, cell_weight, off, 8 >> block_scale[b])
        for i in range(off, off if unread or mixed else off + ncell):
            if cell_weight[i] != cell_weight[off] or cell_mean[i] != cell_mean[off]:
                uniform = False
            if _unsettled(cell_mean, cell_weight, i):
                all_free = False
                if not uniform:
                    break
            elif cell_mean[i] * np.int64(cell_weight[i]) > cell_mean[least] * np.int64(cell_weight[least]):
                least = i
        if not mixed and (uniform or all_free):
            node_child[n] = -1
            node_mean[n] = decode_mean(cell_mean[least], l_min)
            node_weight[n] = cell_weight[least]
            if b < first_block:
                counts[4] += 1
            if off < first_cell:
                counts[5] += ncell
            continue
        if off >= first_cell:
            cell_mean[write_cell:write_cell + ncell] = cell_mean[off:off + ncell]
            cell_weight[write_cell:write_cell + ncell] = cell_weight[off:off + ncell]
            block_offset[b] = write_cell
            write_cell += ncell
        if b >= first_block:
            block_offset[write_block] = block_offset[b]
            block_scale[write_block] = block_scale[b]
            node_child[n] = write_block
            write_block += 1
    counts[1] = write_block
    counts[2] = write_cell


@njit(cache=True, nogil=True)
def _post_order(node_child, roots):
    """Every node under the roots (leaves, block owners, parents) with its scale, children before their
    parent, so a bottom-up pass is one loop."""
    order = np.empty(node_child.shape[0], np.int64)
    scales = np.empty(node_child.shape[0], np.int64)
    count = 0
    depth = 8 * (ROOT_SCALE - BLOCK_SCALE + 1) + 1
    st_node = np.empty(depth, np.int64)
    st_scale = np.empty(depth, np.int64)
    st_done = np.empty(depth, np.bool_)
    for k in range(roots.shape[0]):
        st_node[0], st_scale[0], st_done[0] = roots[k], ROOT_SCALE, False
        top = 1
        while top > 0:
            n, s = st_node[top - 1], st_scale[top - 1]
            c = node_child[n]
            if c >= 0 and s > BLOCK_SCALE and not st_done[top - 1]:
                st_done[top - 1] = True
                for o in range(8):
                    st_node[top], st_scale[top], st_done[top] = c + o, s - 1, False
                    top += 1
                continue
            top -= 1
            order[count], scales[count] = n, s
            count += 1
    return order[:count], scales[:count]


@njit(cache=True, nogil=True)
def prune(node_child, node_mean, node_weight, counts, parents, l_min):
    """Phase 4: merge children that agree, bottom-up over the parents carve() walked into this
    frame, last reached first (supereight's pruning). No other node's children changed, so the
    cost follows the frame, not the map.

    A node whose 8 children are leaves becomes one leaf when they hold one value (lossless: the
    unknown or untouched octants carve split off) or are all settled free (at most SETTLED_FREE *
    l_min); it then holds the least free of them, the summary _free_subtree and release_blocks
    keep. So free space far from surfaces is stored as coarse as the tree allows, however it was
    observed. Returns the number of nodes merged.
    """
    threshold = np.float32(SETTLED_FREE * l_min)
    merged = 0
    for q in range(parents.shape[0] - 1, -1, -1):
        n = parents[q]
        c = node_child[n]
        if c >= 0:
            same = True
            free = True
            least = c
            for o in range(8):
                m = c + o
                if node_child[m] >= 0:
                    same = False
                    free = False
                    break
                if node_mean[m] != node_mean[c] or node_weight[m] != node_weight[c]:
                    same = False
                value = node_mean[m] * np.float32(node_weight[m])
                if node_weight[m] == 0 or value > threshold:
                    free = False
                elif value > node_mean[least] * np.float32(node_weight[least]):
                    least = m
            if same or free:
                node_child[n] = -1
                node_mean[n] = node_mean[least]
                node_weight[n] = node_weight[least]
                node_child[c] = counts[6]  # the group goes on the free list for the next split, not to garbage
                counts[6] = c
                merged += 1
    return merged


@njit(cache=True, nogil=True)
def lookup(node_child, node_mean, node_weight, block_offset, block_scale, cell_mean, cell_weight, point_root, vox,
           l_min):
    """Mean and weight of the leaf or cell holding each voxel (point_root -1: outside every root)."""
    n_points = vox.shape[0]
    mean = np.zeros(n_points, np.float32)
    weight = np.zeros(n_points, np.uint8)
    for p in range(n_points):
        n = point_root[p]
        if n < 0:
            continue
        vx, vy, vz = vox[p, 0], vox[p, 1], vox[p, 2]
        s = ROOT_SCALE
        while s > BLOCK_SCALE and node_child[n] >= 0:
            s -= 1
            n = node_child[n] + ((vx >> s) & 1) + (((vy >> s) & 1) << 1) + (((vz >> s) & 1) << 2)
        b = node_child[n]
        if b >= 0:
            bs = block_scale[b]
            nb = 8 >> bs
            i = block_offset[b] + ((vx & 7) >> bs) + nb * (((vy & 7) >> bs) + nb * ((vz & 7) >> bs))
            mean[p] = decode_mean(cell_mean[i], l_min)
            weight[p] = cell_weight[i]
        else:
            mean[p] = node_mean[n]
            weight[p] = node_weight[n]
    return mean, weight


@njit(cache=True, nogil=True)
def _block_free_pyramid(cell_mean, cell_weight, off, nb, l_min, pyramid):
    """Per aligned cube of a block's cells (level 0: the cells, then 2^3, 4^3, ... of them), the
    largest log-odds in it if every cell in it is observed free, else +inf. Returns the level count."""
    levels = 0
    while (nb >> levels) > 0:
        levels += 1
    for i in range(nb * nb * nb):
        value = decode_mean(cell_mean[off + i], l_min) * cell_weight[off + i]
        pyramid[i] = value if cell_weight[off + i] > 0 and value < 0.0 else np.inf
    src = 0
    for level in range(1, levels):
        n_src = nb >> (level - 1)
        n_dst = nb >> level
        dst = src + n_src ** 3
        for k in range(n_dst):
            for j in range(n_dst):
                for i in range(n_dst):
                    best = -np.inf
                    for o in range(8):
                        v = pyramid[src + (2 * i + (o & 1)) + n_src * ((2 * j + ((o >> 1) & 1)) + n_src * (2 * k + (o >> 2)))]
                        best = max(best, v)
                    pyramid[dst + i + n_dst * (j + n_dst * k)] = best
        src = dst
    return levels


@njit(cache=True, nogil=True, inline="always")
def _level_index(nb, level):
    """Where a level of _block_free_pyramid starts."""
    start = 0
    for m in range(level):
        start += (nb >> m) ** 3
    return start


@njit(cache=True, nogil=True, inline="always")
def _emit(centres, sizes, values, totals, x, y, z, size, value):
    """Count one leaf (totals: count, free volume, occupied volume) and store it where the arrays have room."""
    count = np.int64(totals[0])
    if count < centres.shape[0]:
        centres[count, 0] = x + 0.5 * size
        centres[count, 1] = y + 0.5 * size
        centres[count, 2] = z + 0.5 * size
        sizes[count] = size
        values[count] = value
    totals[0] += 1.0
    if value < 0.0:
        totals[1] += size ** 3
    elif value > 0.0:
        totals[2] += size ** 3


@njit(cache=True, nogil=True, inline="always")
def _emit_block(cell_mean, cell_weight, off, bs, x0, y0, z0, resolution, l_min, merge, pyramid, group, centres, sizes,
                values, totals):
    """walk_leaves for one block: every observed cell, or with `merge` each free cube of cells as one leaf."""
    nb = 8 >> bs
    if not merge or nb == 1:
        for i in range(nb * nb * nb):
            if cell_weight[off + i] > 0:
                _emit(centres, sizes, values, totals, (x0 + (i % nb << bs)) * resolution,
                      (y0 + ((i // nb) % nb << bs)) * resolution, (z0 + (i // (nb * nb) << bs)) * resolution,
                      (1 << bs) * resolution, decode_mean(cell_mean[off + i], l_min) * cell_weight[off + i])
        return
    levels = _block_free_pyramid(cell_mean, cell_weight, off, nb, l_min, pyramid)
    group[0, 0], group[0, 1], group[0, 2], group[0, 3] = levels - 1, 0, 0, 0
    g = 1
    while g > 0:  # depth first through the block's cubes: a free cube is one leaf, else its eight parts
        g -= 1
        level, gi, gj, gk = group[g, 0], group[g, 1], group[g, 2], group[g, 3]
        n_level = nb >> level
        v = pyramid[_level_index(nb, level) + gi + n_level * (gj + n_level * gk)]
        if v == np.inf and level > 0:
            for o in range(8):
                group[g, 0] = level - 1
                group[g, 1] = 2 * gi + (o & 1)
                group[g, 2] = 2 * gj + ((o >> 1) & 1)
                group[g, 3] = 2 * gk + (o >> 2)
                g += 1
            continue
        i = off + gi + nb * (gj + nb * gk)
        if v == np.inf:  # a cell that is not free: itself, if observed
            if cell_weight[i] == 0:
                continue
            v = decode_mean(cell_mean[i], l_min) * cell_weight[i]
        cells = 1 << (bs + level)  # voxels per edge of this cube
        _emit(centres, sizes, values, totals, (x0 + gi * cells) * resolution, (y0 + gj * cells) * resolution,
              (z0 + gk * cells) * resolution, cells * resolution, v)


@njit(cache=True, nogil=True, inline="always")
def _cell_log_odds(cell_mean, cell_weight, i, l_min):
    """Fused log-odds of cell i, 0 where never observed (the bounds' convention for unknown)."""
    w = cell_weight[i]
    return decode_mean(cell_mean[i], l_min) * np.float32(w) if w > 0 else np.float32(0.0)


@njit(cache=True, nogil=True)
def subtree_bounds(node_child, node_mean, node_weight, block_offset, block_scale, cell_mean, cell_weight, roots, l_min,
                   low, high):
    """Per node under the roots, the least (`low`) and the largest (`high`) log-odds in its subtree, a
    voxel never observed counting as 0 (supereight's min and max occupancy): a node is known free
    throughout where high < 0 and known occupied throughout where low > 0, with one lookup."""
    order, scales = _post_order(node_child, roots)
    for q in range(order.shape[0]):
        n = order[q]
        c = node_child[n]
        if c < 0:
            value = node_mean[n] * np.float32(node_weight[n]) if node_weight[n] > 0 else np.float32(0.0)
            low[n] = value
            high[n] = value
        elif scales[q] == BLOCK_SCALE:
            off = block_offset[c]
            nb = 8 >> block_scale[c]
            least, largest = np.float32(np.inf), np.float32(-np.inf)
            for i in range(nb * nb * nb):
                value = _cell_log_odds(cell_mean, cell_weight, off + i, l_min)
                least = min(least, value)
                largest = max(largest, value)
            low[n] = least
            high[n] = largest
        else:
            least, largest = low[c], high[c]
            for o in range(1, 8):
                least = min(least, low[c + o])
                largest = max(largest, high[c + o])
            low[n] = least
            high[n] = largest


@njit(cache=True, nogil=True)
def box_bounds(node_child, node_mean, node_weight, block_offset, block_scale, cell_mean, cell_weight, low, high, l_min,
               pair_box, pair_root, pair_corner, box_lo, box_hi, out_low, out_high):
    """Least and largest log-odds (unknown counting as 0) over voxel boxes [box_lo, box_hi), given as
    (box, root node or -1, root corner) pairs for every root a box overlaps; out_low/out_high hold
    each box's running result. A node wholly inside a box answers from subtree_bounds."""
    depth = 8 * (ROOT_SCALE - BLOCK_SCALE + 1) + 1
    st_node = np.empty(depth, np.int64)
    st_scale = np.empty(depth, np.int64)
    st_corner = np.empty((depth, 3), np.int64)
    for p in range(pair_box.shape[0]):
        b = pair_box[p]
        lo0, lo1, lo2 = box_lo[b, 0], box_lo[b, 1], box_lo[b, 2]
        hi0, hi1, hi2 = box_hi[b, 0], box_hi[b, 1], box_hi[b, 2]
        if pair_root[p] < 0:  # a root never allocated: all unknown
            out_low[b] = min(out_low[b], np.float32(0.0))
            out_high[b] = max(out_high[b], np.float32(0.0))
            continue
        st_node[0], st_scale[0] = pair_root[p], ROOT_SCALE
        st_corner[0, 0], st_corner[0, 1], st_corner[0, 2] = pair_corner[p, 0], pair_corner[p, 1], pair_corner[p, 2]
        top = 1
        while top > 0:
            top -= 1
            n, s = st_node[top], st_scale[top]
            x0, y0, z0 = st_corner[top, 0], st_corner[top, 1], st_corner[top, 2]
            e = np.int64(1) << s
            if x0 >= hi0 or y0 >= hi1 or z0 >= hi2 or x0 + e <= lo0 or y0 + e <= lo1 or z0 + e <= lo2:
                continue
            c = node_child[n]
            if c < 0 or (x0 >= lo0 and y0 >= lo1 and z0 >= lo2 and x0 + e <= hi0 and y0 + e <= hi1 and z0 + e <= hi2):
                out_low[b] = min(out_low[b], low[n])
                out_high[b] = max(out_high[b], high[n])
            elif s > BLOCK_SCALE:
                top = _push_children(st_node, st_scale, st_corner, top, c, s, x0, y0, z0, e >> 1)
            else:
                bs = np.int64(block_scale[c])
                nb = 8 >> bs
                off = block_offset[c]
                for k in range(max(lo2 - z0, 0) >> bs, ((min(hi2 - z0, 8) - 1) >> bs) + 1):
                    for j in range(max(lo1 - y0, 0) >> bs, ((min(hi1 - y0, 8) - 1) >> bs) + 1):
                        for i in range(max(lo0 - x0, 0) >> bs, ((min(hi0 - x0, 8) - 1) >> bs) + 1):
                            value = _cell_log_odds(cell_mean, cell_weight, off + i + nb * (j + nb * k), l_min)
                            out_low[b] = min(out_low[b], value)
                            out_high[b] = max(out_high[b], value)


@njit(cache=True, nogil=True)
def walk_leaves(node_child, node_mean, node_weight, block_offset, block_scale, cell_mean, cell_weight,
                roots, root_corners, resolution, l_min, merge, high, centres, sizes, values):
    """Visit every observed leaf and cell; returns (count, free volume, occupied volume).

    With `merge`, every aligned cube whose leaves and cells are all observed free is one leaf holding
    the largest (least free) of their log-odds: the same state for every voxel in far fewer leaves.
    `high` is subtree_bounds' largest log-odds per node (used only when merging). The first leaves, as
    many as `centres` (N x 3), `sizes` and `values` (log-odds) have room for, are stored in them: a
    caller that knows about how many to expect (the last walk's count) fills arrays of that size in
    one walk, and walks again only when the count came out larger.
    """
    totals = np.zeros(3)
    depth = 8 * (ROOT_SCALE - BLOCK_SCALE + 1) + 1
    st_node = np.empty(depth, np.int64)
    st_scale = np.empty(depth, np.int64)
    st_corner = np.empty((depth, 3), np.int64)
    pyramid = np.empty(586, np.float64)  # 8^3 + 4^3 + 2^3 + 1 + 1
    group = np.empty((64, 4), np.int64)  # within-block stack: level, i, j, k
    for k in range(roots.shape[0]):  # pre-order: the coarsest free cubes, else what lies below
        st_node[0] = roots[k]
        st_scale[0] = ROOT_SCALE
        st_corner[0] = root_corners[k]
        top = 1
        while top > 0:
            top -= 1
            n = st_node[top]
            s = st_scale[top]
            x0, y0, z0 = st_corner[top, 0], st_corner[top, 1], st_corner[top, 2]
            c = node_child[n]
            whole = merge and high[n] < 0.0
            if whole or (c < 0 and node_weight[n] > 0):
                value = high[n] if whole else node_mean[n] * node_weight[n]
                _emit(centres, sizes, values, totals, x0 * resolution, y0 * resolution, z0 * resolution,
                      (1 << s) * resolution, value)
            elif c >= 0 and s > BLOCK_SCALE:
                top = _push_children(st_node, st_scale, st_corner, top, c, s, x0, y0, z0, 1 << (s - 1))
            elif c >= 0:
                _emit_block(cell_mean, cell_weight, block_offset[c], np.int64(block_scale[c]), x0, y0, z0, resolution,
                            l_min, merge, pyramid, group, centres, sizes, values, totals)
    return np.int64(totals[0]), totals[1], totals[2]


@njit(cache=True, nogil=True)
def compact(node_child, node_mean, node_weight, block_offset, block_scale, cell_mean, cell_weight, counts, roots):
    """Copy the live tree into fresh, exactly sized arrays (roots first, in the given order).

    Returns the new arrays; counts is rewritten in place (no garbage left).
    """
    nc = np.empty(max(counts[0], 1), np.int32)
    nm = np.empty(max(counts[0], 1), np.float32)
    nw = np.empty(max(counts[0], 1), np.uint8)
    bo = np.empty(max(counts[1], 1), np.int64)
    bs = np.empty(max(counts[1], 1), np.int8)
    cm = np.empty(max(counts[2], 1), np.int16)
    cw = np.empty(max(counts[2], 1), np.uint8)
    q_old = np.empty(max(counts[0], 1), np.int64)
    q_new = np.empty_like(q_old)
    q_scale = np.empty_like(q_old)
    n_roots = roots.shape[0]
    for k in range(n_roots):
        nm[k] = node_mean[roots[k]]
        nw[k] = node_weight[roots[k]]
        q_old[k] = roots[k]
        q_new[k] = k
        q_scale[k] = ROOT_SCALE
    head = 0
    tail = n_roots
    next_node = n_roots
    next_block = 0
    next_cell = 0
    while head < tail:
        old, new, s = q_old[head], q_new[head], q_scale[head]
        head += 1
        c = node_child[old]
        if c < 0:
            nc[new] = -1
        elif s == BLOCK_SCALE:
            ncell = (8 >> block_scale[c]) ** 3
            src = block_offset[c]
            cm[next_cell:next_cell + ncell] = cell_mean[src:src + ncell]
            cw[next_cell:next_cell + ncell] = cell_weight[src:src + ncell]
            bo[next_block] = next_cell
            bs[next_block] = block_scale[c]
            nc[new] = next_block
            next_block += 1
            next_cell += ncell
        else:
            nc[new] = next_node
            for o in range(8):
                nm[next_node + o] = node_mean[c + o]
                nw[next_node + o] = node_weight[c + o]
                q_old[tail] = c + o
                q_new[tail] = next_node + o
                q_scale[tail] = s - 1
                tail += 1
            next_node += 8
    counts[0], counts[1], counts[2] = next_node, next_block, next_cell
    counts[3], counts[4], counts[5], counts[6] = 0, 0, 0, -1
    return nc[:next_node].copy(), nm[:next_node].copy(), nw[:next_node].copy(), bo[:next_block].copy(), \
        bs[:next_block].copy(), cm[:next_cell].copy(), cw[:next_cell].copy()


STRUCTURE_PROBLEMS = {
    1: "a child group lies outside the node table",
    2: "a node or cell is reached twice",
    3: "a block index lies outside the block table",
    4: "a block scale is not 0, 1, 2 or 3",
    5: "a block's cells lie outside the cell table",
    6: "a weight exceeds the weight cap",
    7: "a mean is not finite",
    8: "nodes, blocks or cells that no root reaches",
    9: "fewer nodes than roots",
    10: "a child index below -1",
}


@njit(cache=True, nogil=True)
def check_structure(node_child, node_mean, node_weight, block_offset, block_scale, cell_mean, cell_weight,
                    n_roots, cap):
    """0 if the arrays form a compact tree under roots 0..n_roots-1, else a STRUCTURE_PROBLEMS key."""
    n_nodes = node_child.shape[0]
    n_blocks = block_offset.shape[0]
    n_cells = cell_mean.shape[0]
    if n_roots > n_nodes:
        return 9
    for a in (node_weight, cell_weight):
        for i in range(a.shape[0]):
            if a[i] > cap:
                return 6
    for i in range(node_mean.shape[0]):
        if not math.isfinite(node_mean[i]):
            return 7
    seen_node = np.zeros(n_nodes, np.bool_)
    seen_block = np.zeros(n_blocks, np.bool_)
    seen_cell = np.zeros(n_cells, np.bool_)
    q_node = np.empty(n_nodes, np.int64)
    q_scale = np.empty(n_nodes, np.int64)
    for k in range(n_roots):
        seen_node[k] = True
        q_node[k] = k
        q_scale[k] = ROOT_SCALE
    head, tail, blocks, cells = 0, n_roots, 0, 0
    while head < tail:
        n, s = q_node[head], q_scale[head]
        head += 1
        c = node_child[n]
        if c < -1:
            return 10
        if c == -1:
            continue
        if s == BLOCK_SCALE:
            if c >= n_blocks:
                return 3
            if seen_block[c]:
                return 2
            seen_block[c] = True
            blocks += 1
            if block_scale[c] < 0 or block_scale[c] > BLOCK_SCALE:
                return 4
            ncell = (8 >> block_scale[c]) ** 3
            if block_offset[c] < 0 or block_offset[c] + ncell > n_cells:
                return 5
            for i in range(block_offset[c], block_offset[c] + ncell):
                if seen_cell[i]:
                    return 2
                seen_cell[i] = True
            cells += ncell
            continue
        if c + 8 > n_nodes:
            return 1
        for o in range(8):
            if seen_node[c + o]:
                return 2
            seen_node[c + o] = True
            q_node[tail] = c + o
            q_scale[tail] = s - 1
            tail += 1
    if tail != n_nodes or blocks != n_blocks or cells != n_cells:
        return 8
    return 0
