#!/usr/bin/env python3
"""Prints the LDR-FLIP values of NVIDIA's implementation for the synthetic image pairs of
flip_test.cpp (FlipReference), as the C++ table that the test compares with. Not part of the test
run; run it when the pairs change:

    /usr/bin/python3 -m venv --system-site-packages /tmp/flipvenv
    /tmp/flipvenv/bin/pip install flip-evaluator==1.7
    /tmp/flipvenv/bin/python tests/render/flip_reference_values.py

The images are made from integer formulas that flip_test.cpp repeats exactly (synthetic_pair).
"""
import numpy as np
import flip_evaluator

W, H = 64, 48
PIXELS = [(0, 0), (20, 10), (31, 24), (63, 47), (21, 24), (24, 20), (40, 30), (10, 40)]


def hash32(x, y, seed):
    x = np.asarray(x, dtype=np.uint32)
    y = np.asarray(y, dtype=np.uint32)
    with np.errstate(over="ignore"):
        h = (x * np.uint32(73856093)) ^ (y * np.uint32(19349663)) ^ np.uint32((seed * 83492791) & 0xFFFFFFFF)
        h ^= h >> np.uint32(13)
        h = h * np.uint32(0x5BD1E995)
        h ^= h >> np.uint32(15)
    return h


def grid():
    return np.meshgrid(np.arange(W), np.arange(H))


def pattern():
    x, y = grid()
    img = np.zeros((H, W, 3), dtype=np.int64)
    img[..., 0] = (x * 255) // (W - 1)
    img[..., 1] = (y * 255) // (H - 1)
    img[..., 2] = ((x + 2 * y) * 8) % 256
    return img


def noisy(img, amplitude, seed):
    x, y = grid()
    out = img.copy()
    for c in range(3):
        n = hash32(x, y, seed * 3 + c).astype(np.int64) % (2 * amplitude + 1) - amplitude
        out[..., c] = np.clip(img[..., c] + n, 0, 255)
    return out


def bar(x0, x1):
    img = np.full((H, W, 3), 40, dtype=np.int64)
    img[:, x0:x1, :] = 255
    return img


def dot(x0, y0):
    img = np.zeros((H, W, 3), dtype=np.int64)
    img[y0:y0 + 2, x0:x0 + 2, :] = 255
    return img


def swapped(img):
    return img[..., [1, 0, 2]]


CASES = [
    ("noise-8", pattern, lambda: noisy(pattern(), 8, 1), 0.0),
    ("noise-40", pattern, lambda: noisy(pattern(), 40, 2), 0.0),
    ("bar-shift", lambda: bar(20, 28), lambda: bar(22, 30), 0.0),
    ("dot-moved", lambda: dot(30, 20), lambda: dot(33, 22), 0.0),
    ("red-green-swap", pattern, lambda: swapped(pattern()), 0.0),
    ("noise-40-20ppd", pattern, lambda: noisy(pattern(), 40, 2), 20.0),
]


def main():
    print(f"// flip-evaluator {getattr(flip_evaluator, '__version__', '1.7')}: name, ppd (0 = default), mean, values at kPixels")
    for name, ref, test, ppd in CASES:
        params = {"ppd": ppd} if ppd > 0 else {}
        r = (ref() / 255.0).astype(np.float32)
        t = (test() / 255.0).astype(np.float32)
        fmap, mean, used = flip_evaluator.evaluate(r, t, "LDR", applyMagma=False, parameters=params)
        fmap = np.asarray(fmap).reshape(H, W)
        values = ", ".join(f"{fmap[y, x]:.6f}" for x, y in PIXELS)
        print(f'    {{"{name}", {ppd:.1f}, {float(fmap.astype(np.float64).mean()):.6f}, {{{values}}}}},  // ppd {used["ppd"]:.4f}')


if __name__ == "__main__":
    main()
