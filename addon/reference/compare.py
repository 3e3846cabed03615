"""Per-pixel error between two renderings of a scene, in 8-bit levels.

Lighting is judged away from silhouette edges: there, which pixels a
triangle covers depends on rasterization rules rather than on the lighting
equation, so edge pixels are counted and left out of the shares.  A pixel
is *coverage* if it differs from the background (clear) colour; it is an
*edge* pixel if its 3×3 neighbourhood, in either image, holds both coverage
and background.  Only the colour channels are compared (alpha is dropped).
"""
from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import images

DIFFERENCE_GAIN = 32          # one level of error shows as 32 in the difference image
EDGE_MARK = (0, 0, 80)        # dim blue: edge pixels, whose difference is not counted


@dataclass
class ImageError:
    within_1: float           # share of non-edge pixels whose largest channel error is <= 1
    within_2: float           # ... <= 2
    mean_abs: float           # mean |a - b| over all pixels and channels
    max_away_from_edges: int  # largest channel error outside the edges
    edge_pixels: int          # pixels left out of the shares and the maximum
    compared_pixels: int      # the non-edge pixels the shares are of
    background: tuple[int, int, int]
    abs_difference: np.ndarray = field(repr=False)  # uint8 (H, W, 3)
    edges: np.ndarray = field(repr=False)           # bool (H, W)

    def difference_image(self, gain: int = DIFFERENCE_GAIN) -> np.ndarray:
        """|a - b| × gain, clamped, with edge pixels in :data:`EDGE_MARK`; uint8 (H, W, 3)."""
        picture = np.minimum(self.abs_difference.astype(np.int32) * gain, 255).astype(np.uint8)
        picture[self.edges] = EDGE_MARK
        return picture

    def summary(self) -> str:
        height, width = self.edges.shape
        return "\n".join([
            f"{width}x{height} pixels, background {','.join(map(str, self.background))}, "
            f"{self.edge_pixels} silhouette-edge pixels left out",
            f"within 1 level:  {_percent(self.within_1)} of {self.compared_pixels} pixels away from edges",
            f"within 2 levels: {_percent(self.within_2)}",
            f"max error away from edges: {self.max_away_from_edges} levels",
            f"mean |a-b|: {self.mean_abs:.4f} levels (all pixels and channels)",
        ])


def _percent(share: float) -> str:
    # Rounded down, so that anything short of all pixels never reads 100.00%.
    return "n/a" if math.isnan(share) else f"{math.floor(share * 10000) / 100:.2f}%"


def _colour(pixels: np.ndarray) -> np.ndarray:
    pixels = np.asarray(pixels)
    if pixels.dtype != np.uint8 or pixels.ndim != 3 or pixels.shape[2] not in (3, 4):
        raise ValueError(f"images must be uint8 (H, W, 3 or 4), not {pixels.dtype} {pixels.shape}")
    return pixels[..., :3]


def border_background(pixels: np.ndarray) -> tuple[int, int, int]:
    """The most common colour on the image's border: the clear colour, for a
    scene that does not fill the window."""
    pixels = _colour(pixels)
    border = np.concatenate([pixels[0], pixels[-1], pixels[:, 0], pixels[:, -1]])
    colours, counts = np.unique(border, axis=0, return_counts=True)
    return tuple(int(level) for level in colours[np.argmax(counts)])


def _mixed_neighbourhoods(coverage: np.ndarray) -> np.ndarray:
    """Pixels whose 3×3 neighbourhood holds both True and False."""
    padded = np.pad(coverage, 1, mode="edge")  # outside the image repeats its border
    height, width = coverage.shape
    windows = [padded[dy:dy + height, dx:dx + width] for dy in range(3) for dx in range(3)]
    return np.logical_or.reduce(windows) & ~np.logical_and.reduce(windows)


def silhouette_edges(a: np.ndarray, b: np.ndarray, background: tuple[int, int, int]) -> np.ndarray:
    """bool (H, W): the pixels near a coverage boundary of either image."""
    edges = np.zeros(a.shape[:2], dtype=bool)
    for pixels in (_colour(a), _colour(b)):
        edges |= _mixed_neighbourhoods(np.any(pixels != np.asarray(background, np.uint8), axis=2))
    return edges


def compare_images(a: np.ndarray, b: np.ndarray, background: tuple[int, int, int] | None = None) -> ImageError:
    """The error of ``b`` against ``a``; ``background`` defaults to
    :func:`border_background` of ``a``."""
    a, b = _colour(a), _colour(b)
    if a.shape != b.shape:
        raise ValueError(f"image sizes differ: {a.shape[1]}x{a.shape[0]} and {b.shape[1]}x{b.shape[0]}")
    background = border_background(a) if background is None else tuple(int(level) for level in background)
    abs_difference = np.abs(a.astype(np.int16) - b.astype(np.int16)).astype(np.uint8)
    edges = silhouette_edges(a, b, background)
    worst = abs_difference.max(axis=2)[~edges]
    return ImageError(
        within_1=float(np.mean(worst <= 1)) if worst.size else math.nan,
        within_2=float(np.mean(worst <= 2)) if worst.size else math.nan,
        mean_abs=float(abs_difference.mean()),
        max_away_from_edges=int(worst.max()) if worst.size else 0,
        edge_pixels=int(edges.sum()),
        compared_pixels=int(worst.size),
        background=background,
        abs_difference=abs_difference,
        edges=edges,
    )


def _background_argument(text: str) -> tuple[int, int, int]:
    try:
        levels = tuple(int(part) for part in text.split(","))
    except ValueError:
        levels = ()
    if len(levels) != 3 or not all(0 <= level <= 255 for level in levels):
        raise argparse.ArgumentTypeError(f"expected R,G,B levels 0-255, not {text!r}")
    return levels


def add_arguments(parser) -> None:
    parser.add_argument("a", type=Path, help="the reference image (PNG or PPM)")
    parser.add_argument("b", type=Path, help="the image judged against it")
    parser.add_argument("--diff", type=Path, help="write the amplified difference here (PNG)")
    parser.add_argument("--background", type=_background_argument, metavar="R,G,B",
                        help="the clear colour (default: the commonest colour on A's border)")


def run(args) -> int:
    try:
        error = compare_images(images.read_image(args.a), images.read_image(args.b), args.background)
        if args.diff is not None:
            images.write_png(args.diff, error.difference_image())
    except (OSError, ValueError) as problem:  # unreadable file (PIL's errors are OSErrors), size mismatch
        print(f"legacygl compare: {problem}", file=sys.stderr)
        return 2
    print(error.summary())
    return 0
