"""Returns and the beam footprint per pixel (docs/returns.md): sub-rays at range edges, the summed
waveform's echoes, the strongest / last / dual pick."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .. import _atomics, embree
from ..sensor.weather import (
    P_ALPHA,
    P_FLOOR,
    P_HALF_DIV,
    P_LAMBDA,
    P_MAX_COUNT,
    P_OVERLAP0,
    P_OVERLAP1,
    P_RAIN_NOISE,
    P_RHO,
    P_STEP,
)
from .scalar import INLINE, JIT, cos_sin, exp_neg, meets_box, normal_of, pixel_word, uniform_of
from .weather import FOG, WEATHER_LABEL, particles_along_beam, table_at

__all__ = ["return_rows"]


# -- returns and the beam footprint (docs/returns.md) ---------------------------------------------------------

_STRONGEST, _LAST, _DUAL = 0, 1, 2  # sensor.returns.RETURN_CODES
_MAX_ECHOES = 16  # echoes a pixel can hold (its sub-rays' surfaces and one weather return)


@njit(**INLINE)
def _pulse(x, r, pulse_length):
    """The received pulse of a target at range r, seen at range x: cos^2(pi (x - r) / L) within L / 2 of r
    (the weather models' sin^2 pulse, centred so that a lone target peaks at its range)."""
    y = x - r
    if abs(y) >= 0.5 * pulse_length:
        return 0.0
    c = math.cos(math.pi * y / pulse_length)
    return c * c


@njit(**INLINE)
def _waveform(x, sub_t, sub_a, order, g0, g1, pulse_length):
    """The summed waveform of sub-rays order[g0:g1] at range x."""
    total = 0.0
    for m in range(g0, g1):
        j = order[m]
        total += sub_a[j] * _pulse(x, sub_t[j], pulse_length)
    return total


@njit(**INLINE)
def _waveform_slope(x, sub_t, sub_a, order, g0, g1, pulse_length):
    """The waveform's first and second derivatives at x (for Newton's steps to its peak)."""
    d1 = 0.0
    d2 = 0.0
    k = math.pi / pulse_length
    for m in range(g0, g1):
        j = order[m]
        y = x - sub_t[j]
        if abs(y) < 0.5 * pulse_length:
            d1 -= sub_a[j] * k * math.sin(2.0 * k * y)
            d2 -= sub_a[j] * 2.0 * k * k * math.cos(2.0 * k * y)
    return d1, d2


@njit(**INLINE)
def _jumps(a, d, b, threshold, floor):
    """Do ranges a, d, b of three consecutive pixels (along a row or a column) hold a jump? The second
    difference |a - 2d + b| must exceed ``threshold`` x d, the ``floor`` (m) and a quarter of the spread
    |a - b|: on a smooth surface, even the ground seen ever more obliquely, the second difference is a
    small part of the first (about 0.14 of it for the ground 20 m out in os1-64's columns), at a
    silhouette it is as large (one neighbour on the other surface); and a jump no larger than the range
    noise mixes into an echo the central ray already gives to within that noise."""
    second = abs(a - 2.0 * d + b)
    return second > threshold * d and second > floor and second > 0.25 * abs(a - b)


_NO_EDGE, _FULL_EDGE = 0, 2  # _edge_kind's answers besides the column jumps' sides, -1 (below) and 1 (above)


@njit(**INLINE)
def _edge_kind(dist, i, row, col, rows, width, threshold, floor):
    """Do the central rays of pixel i's neighbours disagree with its own? 0: no; 2: a hit beside a miss,
    or a jump in range along the row (:func:`_jumps`); -1 or 1: a jump along the column only, toward the
    row below (-1) or above (1), whichever differs more from the pixel. A first or last row has one
    neighbour in its column: its column test is the one of the three rows nearest it (a one-sided
    difference would flag every pixel of the row, the ground's bottom row included)."""
    d = float(dist[i])
    hit = math.isfinite(d)
    base = row * width
    left = float(dist[base + (col - 1) % width])
    right = float(dist[base + (col + 1) % width])
    up = float(dist[i - width]) if row > 0 else d
    down = float(dist[i + width]) if row < rows - 1 else d
    if math.isfinite(left) != hit or math.isfinite(right) != hit:
        return _FULL_EDGE
    if math.isfinite(up) != hit or math.isfinite(down) != hit:
        return _FULL_EDGE
    if not hit:
        return _NO_EDGE
    if _jumps(left, d, right, threshold, floor):
        return _FULL_EDGE
    if rows < 3:
        return _NO_EDGE
    centre = min(max(row, 1), rows - 2) * width + col  # the middle of the three rows nearest this one
    above, mid, below = float(dist[centre - width]), float(dist[centre]), float(dist[centre + width])
    if not _jumps(above, mid, below, threshold, floor):
        return _NO_EDGE
    return -1 if abs(down - d) >= abs(up - d) else 1


@njit(**JIT)
def return_rows(
    isect, scene, scenes, rayhit, counters, done2, width, far, static_semantic, static_reflect, static_normals,
    order, r_first, nrow, j_first, ncol, near, e, b_vec, rt, axis, angle, box_lo, box_hi, u, origin_w, dirs_w,
    asset, face_offset, semantic, reflectivity, normals, instance_ids, rot0, rot1, pos0, pos1, period,
    dist, label, reflect, cos_inc, instance, velocity, key, key2, noise_std, use_noise, use_intensity, use_drop,
    use_cut, attenuation, near_field, threshold, keep_scale, min_range, max_range, shift, r1,
    out_range, out_intensity, out_xyz, out_valid, out2_range, out2_intensity, out2_xyz, out2_label, out2_instance,
    wcode, wkey, wparams, wtable, returns, footprint, sub_offset, sub_weight, edge_threshold, edge_floor, pulse_length,
):  # fmt: skip
    """The third pass of a sweep whose sensor has a return mode other than strongest or a footprint
    (docs/returns.md): per pixel its echoes, the return(s) the mode reports, the effects and outputs.

    Rows are taken from ``counters[2]``, each once :func:`finish_rows` (run with ``finish`` False) has
    published it and its neighbours in ``done2``: a pixel's edge test reads their final central ranges.

    Echoes. Without a footprint, or where :func:`_edge_kind` finds no edge (``edge_threshold`` x range,
    ``edge_floor`` m), the pixel has one: its central ray's hit, as :func:`finish_pixels`. At an edge
    (``footprint`` 1) the beam is cast as sub-rays (``sub_offset`` (S, 2): tangent offsets across the beam,
    horizontal and vertical; ``sub_weight``: each one's share of the beam's power; sub-ray 0 is the central
    ray), each against the static world and the actors whose windows hold the pixel (at a jump along the column
    only, those on the jump's side first, and the rest only if one of them leaves the pixel's surface:
    docs/returns.md), and each hit returns a pulse ``a_j cos^2(pi (x - r_j) / L)`` (``pulse_length`` L = c
    tau_H) with a_j = w_j rho_j |cos theta_j| g(r_j) e^{-2 alpha r_j}. The receiver's waveform is their sum:
    each of its peaks is an echo, at the peak's range and with the peak's height (so a footprint half on a
    surface returns about half its intensity, and two surfaces closer than the pulse's resolution give one echo
    between them: the mixed pixel). An echo's class, instance and velocity are those of the sub-ray that
    contributes most at its peak.

    Weather (``wcode`` > 0) acts on the echoes as :func:`finish_pixels_weather` on the one hard return:
    extinction on each, the particles (drawn in front of the nearest echo) dimming them all, and the
    weather's own return, if above the noise floor, as one more echo.

    The mode (``returns``): 0 the strongest echo (the weather's only if strictly stronger), 1 the farthest,
    2 the strongest as the first return and, as the second, the farthest if it is not the strongest, else
    the second strongest (Velodyne's dual mode). Each reported return goes through the sensor's noise,
    detection and range cut: the first with the pixel's own random word (as :func:`finish_pixels`), the
    second with word i of ``key2``; a second return kept where the first was lost becomes the first.
    ``out2_*`` hold the second return (zeros where there is none).
    """
    address = rayhit.ctypes.data
    rows = dist.size // width
    n_sub = sub_weight.size
    sub_t = np.empty(n_sub)
    sub_a = np.empty(n_sub)  # each hit's returned power (its share of the beam's, at an edge)
    sub_w = np.empty(n_sub)  # its share of the beam
    sub_refl = np.empty(n_sub)
    sub_cos = np.empty(n_sub)
    sub_label = np.empty(n_sub, np.uint8)
    sub_inst = np.empty(n_sub, np.int32)
    sub_vel = np.empty((n_sub, 3))
    sub_order = np.empty(n_sub, np.int64)
    hit_vel = np.empty(3)
    # the actors whose windows hold the row, then the pixel (in ``order``'s order, so that of two hits at
    # the same range the same one wins): found once per row and per edge pixel, not per sub-ray and actor
    row_actors = np.empty(order.size, np.int64)
    pixel_actors = np.empty(order.size, np.int64)
    echo_r = np.empty(_MAX_ECHOES)
    echo_a = np.empty(_MAX_ECHOES)
    echo_refl = np.empty(_MAX_ECHOES)
    echo_src = np.empty(_MAX_ECHOES, np.int64)  # the sub-ray it came from; -1: the weather
    threshold4 = threshold**4
    weather_on = wcode != 0
    alpha = wparams[P_ALPHA]
    total_alpha = alpha + attenuation
    floor = wparams[P_FLOOR]
    step = wparams[P_STEP]
    rho, lam, half_div = wparams[P_RHO], wparams[P_LAMBDA], wparams[P_HALF_DIV]
    overlap0, overlap1 = wparams[P_OVERLAP0], wparams[P_OVERLAP1]
    rain_noise = wparams[P_RAIN_NOISE]
    most = int(wparams[P_MAX_COUNT])
    reach = (wtable.shape[1] - 1) * step
    while True:
        row = _atomics.claim(counters, 2)
        if row >= rows:
            break
        for r_wait in range(max(row - 1, 0), min(row + 2, rows)):
            while not _atomics.is_published(done2, r_wait):
                pass  # a neighbour row's actors are still being cast
        n_row_actors = 0
        if footprint != 0:
            for oi in range(order.size):
                k = order[oi]
                if r_first[k] <= row < r_first[k] + nrow[k]:
                    row_actors[n_row_actors] = k
                    n_row_actors += 1
        for i in range(row * width, (row + 1) * width):
            col = i - row * width
            # -- the sub-rays' hits (only the central ray's away from edges) --
            count = 0
            kind = _edge_kind(dist, i, row, col, rows, width, edge_threshold, edge_floor) if footprint != 0 else 0
            edge = kind != _NO_EDGE
            d0 = float(dist[i])
            if math.isfinite(d0):
                sub_t[0] = d0
                sub_refl[0], sub_cos[0] = reflect[i], cos_inc[i]
                sub_label[0], sub_inst[0] = label[i], instance[i]
                for j in range(3):
                    sub_vel[0, j] = velocity[i, j]
                sub_w[0] = sub_weight[0] if edge else 1.0
                count = 1
            if edge:
                dx0, dy0, dz0 = float(dirs_w[i, 0]), float(dirs_w[i, 1]), float(dirs_w[i, 2])
                hxy = math.hypot(dx0, dy0)
                if hxy > 1e-9:  # across the beam: horizontal, then the beam x horizontal ("up")
                    e1x, e1y, e1z = -dy0 / hxy, dx0 / hxy, 0.0
                else:
                    e1x, e1y, e1z = 0.0, 1.0, 0.0
                e2x, e2y, e2z = dy0 * e1z - dz0 * e1y, dz0 * e1x - dx0 * e1z, dx0 * e1y - dy0 * e1x
                ox_w, oy_w, oz_w = origin_w[i, 0], origin_w[i, 1], origin_w[i, 2]
                uu = float(u[i])
                n_pixel_actors = 0
                for oi in range(n_row_actors):
                    k = row_actors[oi]
                    # windows are one row wider when the footprint is on (lidar._plan_actors)
                    if (col - j_first[k]) % width < ncol[k]:
                        pixel_actors[n_pixel_actors] = k
                        n_pixel_actors += 1
                # A jump along the column only: the sub-rays on its side are cast first, and if each hits
                # where the pixel's own surface, extended from its other neighbour in the column, lies
                # (within the edge test's tolerance), the boundary is not in the footprint: a straight one
                # that crosses it but passes no row neighbour runs close to the row (os1-64: within 16 deg),
                # so those sub-rays lie nearest it. The pixel is then its central ray, as away from edges.
                probing = kind != _FULL_EDGE
                crossed = False
                slope = 0.0  # the pixel's surface: range per tangent across the beam, toward the jump
                other = i + width if kind > 0 else i - width  # the neighbour on the far side from the jump
                if probing and 0 <= other < dist.size:
                    gap = math.sqrt(
                        (dirs_w[other, 0] - dx0) ** 2 + (dirs_w[other, 1] - dy0) ** 2 + (dirs_w[other, 2] - dz0) ** 2
                    )
                    slope = (d0 - float(dist[other])) / gap
                tolerance = max(edge_threshold * d0, edge_floor)
                for phase in range(2):
                    if phase == 1 and not (probing and crossed):
                        break
                    for s in range(1, n_sub):
                        if probing and (sub_offset[s, 1] * kind > 0.0) != (phase == 0):
                            continue
                        a1, a2 = sub_offset[s, 0], sub_offset[s, 1]
                        x = dx0 + a1 * e1x + a2 * e2x
                        y = dy0 + a1 * e1y + a2 * e2y
                        z = dz0 + a1 * e1z + a2 * e2z
                        norm = math.sqrt(x * x + y * y + z * z)
                        x, y, z = np.float32(x / norm), np.float32(y / norm), np.float32(z / norm)
                        best = math.inf
                        hit_label, hit_refl, hit_cos, hit_inst = np.uint8(0), 0.0, 0.0, np.int32(0)
                        vx, vy, vz = 0.0, 0.0, 0.0
                        if scene != 0:
                            t, f = embree.intersect(isect, scene, address, ox_w, oy_w, oz_w, x, y, z, far)
                            if f >= 0:
                                best = float(t)
                                hit_label, hit_refl = static_semantic[f], float(static_reflect[f])
                                hit_cos = abs(
                                    static_normals[f, 0] * x + static_normals[f, 1] * y + static_normals[f, 2] * z
                                )
                        for oi in range(n_pixel_actors):
                            k = pixel_actors[oi]
                            lim = np.float32(best) if math.isfinite(best) else np.float32(np.inf)
                            if lim <= near[k]:
                                continue
                            ox, oy, oz = (
                                uu * e[k, 0] - b_vec[k, 0],
                                uu * e[k, 1] - b_vec[k, 1],
                                uu * e[k, 2] - b_vec[k, 2],
                            )
                            dx = rt[k, 0, 0] * x + rt[k, 0, 1] * y + rt[k, 0, 2] * z
                            dy = rt[k, 1, 0] * x + rt[k, 1, 1] * y + rt[k, 1, 2] * z
                            dz = rt[k, 2, 0] * x + rt[k, 2, 1] * y + rt[k, 2, 2] * z
                            if angle[k] != 0.0:
                                kx, ky, kz = axis[k, 0], axis[k, 1], axis[k, 2]
                                c, sn = cos_sin(-uu * angle[k])
                                kd = (kx * ox + ky * oy + kz * oz) * (1.0 - c)
                                ox, oy, oz = (
                                    ox * c + (ky * oz - kz * oy) * sn + kx * kd,
                                    oy * c + (kz * ox - kx * oz) * sn + ky * kd,
                                    oz * c + (kx * oy - ky * ox) * sn + kz * kd,
                                )
                                kd = (kx * dx + ky * dy + kz * dz) * (1.0 - c)
                                dx, dy, dz = (
                                    dx * c + (ky * dz - kz * dy) * sn + kx * kd,
                                    dy * c + (kz * dx - kx * dz) * sn + ky * kd,
                                    dz * c + (kx * dy - ky * dx) * sn + kz * kd,
                                )
                            lo_x, lo_y, lo_z = box_lo[k, 0], box_lo[k, 1], box_lo[k, 2]
                            if not meets_box(ox, oy, oz, dx, dy, dz, lo_x, lo_y, lo_z, box_hi[k, 0], box_hi[k, 1],
                                              box_hi[k, 2], lim):  # fmt: skip
                                continue
                            ox, oy, oz = np.float32(ox), np.float32(oy), np.float32(oz)
                            dx, dy, dz = np.float32(dx), np.float32(dy), np.float32(dz)
                            t, f = embree.intersect(isect, scenes[asset[k]], address, ox, oy, oz, dx, dy, dz, lim)
                            if f < 0 or not t < lim:
                                continue
                            g = face_offset[asset[k]] + f
                            best = float(t)
                            hit_label, hit_refl, hit_inst = semantic[g], float(reflectivity[g]), instance_ids[k]
                            hit_cos = abs(normals[g, 0] * dx + normals[g, 1] * dy + normals[g, 2] * dz)
                            bx, by, bz = float(ox) + best * dx, float(oy) + best * dy, float(oz) + best * dz
                            for j in range(3):
                                end = rot1[k, j, 0] * bx + rot1[k, j, 1] * by + rot1[k, j, 2] * bz + pos1[k, j]
                                start = rot0[k, j, 0] * bx + rot0[k, j, 1] * by + rot0[k, j, 2] * bz + pos0[k, j]
                                hit_vel[j] = (end - start) / period
                            vx, vy, vz = hit_vel[0], hit_vel[1], hit_vel[2]
                        if probing and phase == 0:
                            expected = d0 + slope * abs(sub_offset[s, 1])
                            crossed = crossed or not abs(best - expected) <= tolerance  # so does a miss
                        if math.isfinite(best):
                            sub_t[count] = best
                            sub_refl[count], sub_cos[count] = hit_refl, hit_cos
                            sub_label[count], sub_inst[count] = hit_label, hit_inst
                            sub_vel[count, 0], sub_vel[count, 1], sub_vel[count, 2] = vx, vy, vz
                            sub_w[count] = sub_weight[s]
                            count += 1
                if probing and not crossed:
                    edge = False
                    count = 1
            # -- each sub-ray's returned power (finish_pixels' law, times its share of the beam) --
            nearest = math.inf
            for m in range(count):
                t = sub_t[m]
                falloff = near_field / max(t, near_field)
                physical = float(sub_refl[m]) * float(sub_cos[m]) * falloff * falloff
                if weather_on:
                    physical *= exp_neg(2.0 * total_alpha * t)
                elif attenuation > 0.0:
                    physical *= exp_neg(2.0 * attenuation * t)
                sub_a[m] = physical * sub_w[m] if edge else physical
                nearest = min(nearest, t)
            # -- the weather's own return, and what its particles pass on (finish_pixels_weather) --
            seed = pixel_word(wkey, i)
            w_range, w_intensity, w_reflect = 0.0, 0.0, 0.0
            if wcode == FOG:
                w_range = table_at(wtable, 0, nearest, step)
                w_intensity = table_at(wtable, 1, nearest, step)
                w_reflect = w_intensity
            elif weather_on and most > 0:
                count_mean = table_at(wtable, 0, min(nearest, reach), step)
                through, w_range, w_intensity, w_reflect = particles_along_beam(
                    wtable, seed, count_mean, most, step, near_field, overlap0, overlap1, total_alpha, half_div,
                    floor, rho, lam,
                )  # fmt: skip
                for m in range(count):
                    sub_a[m] *= through
            # -- echoes: the waveform's peaks --
            n_echo = 0
            if not edge:
                if count:
                    echo_r[0], echo_a[0], echo_refl[0], echo_src[0] = sub_t[0], sub_a[0], sub_refl[0], 0
                    n_echo = 1
            else:
                n_echo = _echoes(count, sub_t, sub_a, sub_w, sub_refl, sub_order, pulse_length, echo_r, echo_a,
                                 echo_refl, echo_src)  # fmt: skip
            if weather_on and w_intensity >= floor and n_echo < _MAX_ECHOES:
                echo_r[n_echo], echo_a[n_echo], echo_src[n_echo] = w_range, w_intensity, -1
                echo_refl[n_echo] = w_reflect
                n_echo += 1
            # -- the return(s) the mode reports --
            first, second = -1, -1
            if n_echo:
                strong = 0
                for n in range(1, n_echo):
                    if echo_a[n] > echo_a[strong]:
                        strong = n
                farthest = 0
                for n in range(1, n_echo):
                    if echo_r[n] > echo_r[farthest]:
                        farthest = n
                if returns == _LAST:
                    first = farthest
                else:
                    first = strong
                    if returns == _DUAL and n_echo > 1:
                        if farthest != strong:
                            second = farthest
                        else:
                            for n in range(n_echo):
                                if n != strong and (second < 0 or echo_a[n] > echo_a[second]):
                                    second = n
            # -- the sensor's effects on each, as finish_pixels / finish_pixels_weather --
            keep1, m1 = _detect(first, echo_r, echo_a, pixel_word(key, i), seed, use_noise, noise_std, rain_noise,
                                use_drop, threshold4, keep_scale, use_cut, min_range, max_range)  # fmt: skip
            word2 = pixel_word(key2, i)
            keep2, m2 = _detect(second, echo_r, echo_a, word2, pixel_word(word2, 1),
                                use_noise, noise_std, rain_noise, use_drop, threshold4, keep_scale, use_cut,
                                min_range, max_range)  # fmt: skip
            if keep2 and not keep1:  # what the sensor detected comes first
                first, m1, keep1, second, keep2 = second, m2, True, -1, False
            dx, dy, dz = float(dirs_w[i, 0]), float(dirs_w[i, 1]), float(dirs_w[i, 2])
            bx = r1[0, 0] * dx + r1[1, 0] * dy + r1[2, 0] * dz
            by = r1[0, 1] * dx + r1[1, 1] * dy + r1[2, 1] * dz
            bz = r1[0, 2] * dx + r1[1, 2] * dy + r1[2, 2] * dz
            out_valid[i] = keep1
            if keep1:
                out_range[i] = m1
                out_intensity[i] = echo_a[first] if use_intensity else echo_refl[first]
                src = echo_src[first]
                if src < 0:
                    label[i], instance[i] = WEATHER_LABEL, 0
                    for j in range(3):
                        velocity[i, j] = 0.0
                else:
                    label[i], instance[i] = sub_label[src], sub_inst[src]
                    for j in range(3):
                        velocity[i, j] = sub_vel[src, j]
                out_xyz[i, 0] = u[i] * shift[0] + m1 * bx
                out_xyz[i, 1] = u[i] * shift[1] + m1 * by
                out_xyz[i, 2] = u[i] * shift[2] + m1 * bz
            else:
                out_range[i] = 0.0
                out_intensity[i] = 0.0
                label[i] = 0
                instance[i] = 0
                for j in range(3):
                    out_xyz[i, j] = 0.0
                    velocity[i, j] = 0.0
            if keep2:
                out2_range[i] = m2
                out2_intensity[i] = echo_a[second] if use_intensity else echo_refl[second]
                src = echo_src[second]
                out2_label[i] = WEATHER_LABEL if src < 0 else sub_label[src]
                out2_instance[i] = 0 if src < 0 else sub_inst[src]
                out2_xyz[i, 0] = u[i] * shift[0] + m2 * bx
                out2_xyz[i, 1] = u[i] * shift[1] + m2 * by
                out2_xyz[i, 2] = u[i] * shift[2] + m2 * bz
            else:
                out2_range[i] = 0.0
                out2_intensity[i] = 0.0
                out2_label[i] = 0
                out2_instance[i] = 0
                for j in range(3):
                    out2_xyz[i, j] = 0.0


@njit(**INLINE)
def _detect(n, echo_r, echo_a, word, rain_word, use_noise, noise_std, rain_noise, use_drop, threshold4, keep_scale,
            use_cut, min_range, max_range):  # fmt: skip
    """Echo n (-1: none) through the sensor's noise, detection and range cut, as finish_pixels_weather
    does it (finish_pixels where there is no rain noise): (kept, measured range)."""
    if n < 0:
        return False, 0.0
    d = echo_r[n]
    measured = d
    if use_noise:
        measured = d + normal_of(word) * noise_std
        if rain_noise > 0.0:
            measured += normal_of(rain_word) * rain_noise * d
    keep = measured > 0.0
    if keep and use_drop:
        i2 = echo_a[n] * echo_a[n]
        keep = uniform_of(word) * (i2 * i2 + threshold4) < keep_scale * (i2 * i2)
    if keep and use_cut:
        keep = min_range <= measured <= max_range
    return keep, measured


@njit(**INLINE)  # per edge pixel: a call would count references on its eleven arrays
def _echoes(count, sub_t, sub_a, sub_w, sub_refl, order, pulse_length, echo_r, echo_a, echo_refl, echo_src):
    """The peaks of the summed waveform of ``count`` sub-ray hits (see :func:`return_rows`): their ranges,
    heights, reflectivities (the illuminated share of the beam times each surface's reflectivity, weighted
    by the pulse there) and source sub-rays (the largest contribution at the peak); returns how many.

    Hits are sorted by range and split where consecutive ones lie a pulse length L apart (their pulses do
    not overlap). A group spanning at most L / 16 has one peak, at its power-weighted mean range (Taylor:
    within about (span / L)^2 x span of the true peak); a wider one (a mixed pixel) is searched on a grid
    of L / 32 over its span and each local maximum refined by Newton's steps within its cell."""
    for m in range(count):  # insertion sort of the hits by range (a handful)
        order[m] = m
        q = m
        while q > 0 and sub_t[order[q - 1]] > sub_t[order[q]]:
            order[q - 1], order[q] = order[q], order[q - 1]
            q -= 1
    n_echo = 0
    g0 = 0
    while g0 < count:
        g1 = g0 + 1
        while g1 < count and sub_t[order[g1]] - sub_t[order[g1 - 1]] < pulse_length:
            g1 += 1
        lo_r, hi_r = sub_t[order[g0]], sub_t[order[g1 - 1]]
        first = n_echo
        if hi_r - lo_r <= pulse_length / 16.0:
            total, moment = 0.0, 0.0
            for m in range(g0, g1):
                total += sub_a[order[m]]
                moment += sub_a[order[m]] * sub_t[order[m]]
            if n_echo < _MAX_ECHOES:
                echo_r[n_echo] = moment / total if total > 0.0 else 0.5 * (lo_r + hi_r)
                n_echo += 1
        else:
            cells = max(math.ceil((hi_r - lo_r) / (pulse_length / 32.0)), 1)
            cell = (hi_r - lo_r) / cells
            before = -1.0
            here = _waveform(lo_r, sub_t, sub_a, order, g0, g1, pulse_length)
            for c in range(cells + 1):
                after = -1.0
                if c < cells:
                    after = _waveform(lo_r + (c + 1) * cell, sub_t, sub_a, order, g0, g1, pulse_length)
                if here > 0.0 and here >= before and here > after and n_echo < _MAX_ECHOES:
                    x0 = lo_r + c * cell
                    x = x0
                    for _ in range(4):
                        s1, s2 = _waveform_slope(x, sub_t, sub_a, order, g0, g1, pulse_length)
                        if s2 >= 0.0:
                            break
                        x = min(max(x - s1 / s2, x0 - cell), x0 + cell)
                    echo_r[n_echo] = x
                    n_echo += 1
                before, here = here, after
            if n_echo == first and n_echo < _MAX_ECHOES:  # all powers 0 (grazing): the group's middle
                echo_r[n_echo] = 0.5 * (lo_r + hi_r)
                n_echo += 1
        for n in range(first, n_echo):
            x = echo_r[n]
            height, refl, best, src = 0.0, 0.0, -1.0, order[g0]
            for m in range(g0, g1):
                j = order[m]
                wgt = _pulse(x, sub_t[j], pulse_length)
                height += sub_a[j] * wgt
                refl += sub_w[j] * sub_refl[j] * wgt
                if sub_a[j] * wgt > best:
                    best, src = sub_a[j] * wgt, j
            echo_a[n], echo_refl[n], echo_src[n] = height, refl, src
        g0 = g1
    return n_echo
