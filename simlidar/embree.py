"""Embree 4, called directly: the library embreex ships, bound with ctypes and cast from numba.

embreex's Python API casts a whole batch of rays per call, from precomputed arrays. The sweep
wants more: to make each ray where it is cast, cast it against the static world and then, cut
at that hit, against the few actors whose window it lies in, and turn the hit into outputs, all
in one compiled pass with no per-batch Python in between. So the kernels call Embree's
``rtcIntersect1`` themselves, through a function pointer handed to them as an argument (numba's
first-class functions; an argument, not a global, so that the compiled kernels can be cached).

Only what the engine needs is bound: one device, triangle-mesh scenes built once, and single-ray
intersection. The library is the ``libembree4`` bundled in the embreex wheel, so it is exactly
the Embree that embreex's own API runs (the asset tests cast through both).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import threading
import warnings
from pathlib import Path

import numba.experimental.function_type  # noqa: F401  (registers first-class function objects with numba)
import numpy as np
from numba import carray, njit, types
from numba.core.errors import NumbaExperimentalFeatureWarning
from numba.extending import intrinsic

# Kernels take Embree's function pointer as a first-class function argument, on purpose (see above).
warnings.filterwarnings("ignore", "First-class function type", NumbaExperimentalFeatureWarning)

__all__ = ["INTERSECT", "TriangleScene", "cast_rays", "intersect", "new_rayhit"]

_RTC_GEOMETRY_TYPE_TRIANGLE = 0
_RTC_BUFFER_TYPE_INDEX = 0
_RTC_BUFFER_TYPE_VERTEX = 1
_RTC_FORMAT_UINT3 = 0x5003
_RTC_FORMAT_FLOAT3 = 0x9003
_RTC_BUILD_QUALITY_HIGH = 2
_ERRORS = {1: "unknown error", 2: "invalid argument", 3: "invalid operation", 4: "out of memory",
           5: "unsupported CPU", 6: "cancelled", 7: "level zero raytracing support missing"}  # fmt: skip


def _find_library() -> Path:
    """The libembree4 of the embreex wheel (``embreex.libs/`` on Linux, ``.dylibs`` on macOS)."""
    import embreex

    root = Path(embreex.__file__).resolve().parent
    for folder in (root.parent / "embreex.libs", root / ".dylibs", root):
        found = sorted(folder.glob("libembree4*.so*")) + sorted(folder.glob("libembree4*.dylib"))
        found += sorted(folder.glob("embree4*.dll"))
        if found:
            return found[0]
    system = ctypes.util.find_library("embree4")
    if system:
        return Path(system)
    raise RuntimeError(f"cannot find the Embree 4 library that embreex {embreex.__file__} was built with")


def _bind(lib: ctypes.CDLL) -> None:
    p, u, s, i = ctypes.c_void_p, ctypes.c_uint, ctypes.c_size_t, ctypes.c_int
    for name, res, args in (
        ("rtcNewDevice", p, [ctypes.c_char_p]),
        ("rtcGetDeviceError", i, [p]),
        ("rtcNewScene", p, [p]),
        ("rtcReleaseScene", None, [p]),
        ("rtcSetSceneBuildQuality", None, [p, i]),
        ("rtcCommitScene", None, [p]),
        ("rtcNewGeometry", p, [p, i]),
        ("rtcSetNewGeometryBuffer", p, [p, i, u, i, s, s]),
        ("rtcCommitGeometry", None, [p]),
        ("rtcAttachGeometry", u, [p, p]),
        ("rtcReleaseGeometry", None, [p]),
    ):
        fn = getattr(lib, name)
        fn.restype, fn.argtypes = res, args


class _Embree:
    """The loaded library and its one device (a device per scene would start a thread pool each)."""

    def __init__(self):
        self.lib = ctypes.CDLL(str(_find_library()))
        _bind(self.lib)
        self.device = self.lib.rtcNewDevice(None)
        if not self.device:
            raise RuntimeError("Embree could not create a device (rtcNewDevice returned NULL)")

    def check(self, what: str) -> None:
        code = self.lib.rtcGetDeviceError(self.device)
        if code:
            raise RuntimeError(f"Embree failed to {what}: {_ERRORS.get(code, f'error {code}')}")


_STATE: _Embree | None = None
_STATE_LOCK = threading.Lock()


def _embree() -> _Embree:
    global _STATE
    with _STATE_LOCK:
        if _STATE is None:
            _STATE = _Embree()
        return _STATE


class _FunctionPointer(types.WrapperAddressProtocol):
    """A C function handed to compiled kernels as an argument (numba's wrapper address protocol)."""

    def __init__(self, name: str, signature):
        self._name, self._signature, self._address = name, signature, None

    def __wrapper_address__(self) -> int:
        if self._address is None:
            self._address = ctypes.cast(getattr(_embree().lib, self._name), ctypes.c_void_p).value
        return self._address

    def signature(self):
        return self._signature


# void rtcIntersect1(RTCScene scene, RTCRayHit* rayhit, RTCIntersectArguments* args): pointers as integers.
INTERSECT = _FunctionPointer("rtcIntersect1", types.void(types.uintp, types.uintp, types.uintp))


class TriangleScene:
    """One triangle mesh in an Embree BVH, built (high quality) and committed at construction.

    vertices: (V, 3) float, converted to float32; faces: (F, 3) vertex indices, F >= 1.
    ``handle`` is the scene pointer the kernels cast against; it lives as long as this object.
    """

    def __init__(self, vertices: np.ndarray, faces: np.ndarray):
        vertices = np.ascontiguousarray(vertices, dtype=np.float32)
        faces = np.asarray(faces)
        if vertices.ndim != 2 or vertices.shape[1] != 3 or faces.ndim != 2 or faces.shape[1] != 3:
            raise ValueError(f"TriangleScene wants (V, 3) vertices, (F, 3) faces; got {vertices.shape}, {faces.shape}")
        if len(faces) == 0:
            raise ValueError("TriangleScene needs at least one triangle")
        if faces.min() < 0 or faces.max() >= len(vertices):
            raise ValueError(f"face indices must lie in [0, {len(vertices)})")
        if not np.all(np.isfinite(vertices)):
            raise ValueError("vertices hold NaN or inf")
        faces = np.ascontiguousarray(faces, dtype=np.uint32)
        self._embree = state = _embree()
        lib = state.lib
        scene = lib.rtcNewScene(state.device)
        geometry = lib.rtcNewGeometry(state.device, _RTC_GEOMETRY_TYPE_TRIANGLE)
        # Embree-owned buffers (copied in): Embree reads 16 bytes at the last vertex, which a shared
        # numpy array would not guarantee.
        v = lib.rtcSetNewGeometryBuffer(geometry, _RTC_BUFFER_TYPE_VERTEX, 0, _RTC_FORMAT_FLOAT3, 12, len(vertices))
        f = lib.rtcSetNewGeometryBuffer(geometry, _RTC_BUFFER_TYPE_INDEX, 0, _RTC_FORMAT_UINT3, 12, len(faces))
        if not v or not f:
            state.check("allocate a geometry buffer")
        ctypes.memmove(v, vertices.ctypes.data, vertices.nbytes)
        ctypes.memmove(f, faces.ctypes.data, faces.nbytes)
        lib.rtcCommitGeometry(geometry)
        lib.rtcAttachGeometry(scene, geometry)
        lib.rtcReleaseGeometry(geometry)
        lib.rtcSetSceneBuildQuality(scene, _RTC_BUILD_QUALITY_HIGH)
        lib.rtcCommitScene(scene)
        state.check(f"build a BVH of {len(faces)} triangles")
        self.handle = int(scene)

    def __del__(self):
        handle, self.handle = getattr(self, "handle", 0), 0
        if handle:
            self._embree.lib.rtcReleaseScene(handle)


_JIT = {"nogil": True, "cache": True, "error_model": "numpy"}
_INVALID = np.uint32(0xFFFFFFFF)  # RTC_INVALID_GEOMETRY_ID
_MASK_ALL = np.uint32(0xFFFFFFFF)

# RTCRayHit, as 32-bit words: org_x, org_y, org_z, tnear, dir_x, dir_y, dir_z, time, tfar, mask, id, flags
# (the RTCRay, 48 bytes), then Ng_x, Ng_y, Ng_z, u, v, primID, geomID, instID[0]; 16-byte aligned.
_RAYHIT_WORDS = 24


def new_rayhit() -> np.ndarray:
    """Scratch memory for one thread's casts: an RTCRayHit (float32 words), 16-byte aligned."""
    store = np.zeros(_RAYHIT_WORDS + 4, np.float32)
    skip = (-store.ctypes.data % 16) // 4
    return store[skip : skip + _RAYHIT_WORDS]


@intrinsic
def _words(typingctx, address, dtype):
    """The 32-bit words at ``address``, as a pointer of ``dtype`` (float32 or uint32) for numba.carray."""
    target = dtype.dtype if isinstance(dtype, types.NumberClass) else dtype
    sig = types.CPointer(target)(address, dtype)

    def codegen(context, builder, signature, args):
        return builder.inttoptr(args[0], context.get_value_type(signature.return_type))

    return sig, codegen


@njit(**_JIT, inline="always")
def intersect(fn, scene, address, ox, oy, oz, dx, dy, dz, far):
    """Nearest hit of the ray o + t d, 0 <= t <= far, in ``scene``: (t, face index), (far, -1) on a miss.

    ``fn`` is :data:`INTERSECT`; ``address`` that of the calling thread's :func:`new_rayhit`, which
    the caller keeps alive. An address and views without a reference count, not an array argument:
    per ray, counting references to array arguments (atomic operations) costs more than the rest.
    """
    rh = carray(_words(address, np.float32), _RAYHIT_WORDS)
    ih = carray(_words(address, np.uint32), _RAYHIT_WORDS)
    rh[0], rh[1], rh[2], rh[3] = ox, oy, oz, 0.0
    rh[4], rh[5], rh[6], rh[7] = dx, dy, dz, 0.0
    rh[8] = far
    ih[9], ih[10], ih[11] = _MASK_ALL, 0, 0
    ih[18], ih[19] = _INVALID, _INVALID
    fn(np.uint64(scene), address, np.uint64(0))
    if ih[18] == _INVALID:
        return far, -1
    return rh[8], np.int64(ih[17])


@njit(**_JIT)
def cast_rays(fn, scene, rayhit, origins, directions, dist, prim, first, step, block):
    """Cast the rays of blocks first, first + step, ... (``block`` rays each): ``dist`` holds each
    ray's limit on entry and its hit distance (``inf`` for a miss) on return; ``prim`` gets the
    face index (-1 for a miss). ``rayhit``: the calling thread's :func:`new_rayhit`."""
    address = rayhit.ctypes.data
    n = dist.size
    for start in range(first * block, n, step * block):
        for i in range(start, min(start + block, n)):
            t, f = intersect(
                fn, scene, address, origins[i, 0], origins[i, 1], origins[i, 2],
                directions[i, 0], directions[i, 1], directions[i, 2], dist[i],
            )  # fmt: skip
            dist[i] = t if f >= 0 else np.inf
            prim[i] = f
