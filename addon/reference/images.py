"""Reading and writing images as numpy arrays of 8-bit levels, via Pillow."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image


def _as_levels(image: Image.Image) -> np.ndarray:
    """(H, W, 4) if the image has alpha, else (H, W, 3), uint8."""
    if image.mode.startswith("I"):
        # 16-bit greyscale: round to the nearest 8-bit level rather than clip.
        grey = np.asarray(image, dtype=np.int64)
        return np.repeat(((grey + 128) // 257).clip(0, 255).astype(np.uint8)[..., None], 3, axis=2)
    has_alpha = image.mode in ("RGBA", "LA", "PA") or "transparency" in image.info
    return np.asarray(image.convert("RGBA" if has_alpha else "RGB"), dtype=np.uint8)


def _read(path: Path, expected_format: str) -> np.ndarray:
    with Image.open(path) as image:
        if image.format != expected_format:
            raise ValueError(f"{path} is {image.format or 'not an image'}, not {expected_format}")
        return _as_levels(image)


def read_png(path: Path) -> np.ndarray:
    """A PNG as uint8 (H, W, 3), or (H, W, 4) where it has alpha."""
    return _read(Path(path), "PNG")


def read_ppm(path: Path) -> np.ndarray:
    """A binary or text PPM/PGM as uint8 (H, W, 3)."""
    return _read(Path(path), "PPM")


def read_image(path: Path) -> np.ndarray:
    """PNG or PPM, whichever the file is."""
    with Image.open(path) as image:
        if image.format not in ("PNG", "PPM"):
            raise ValueError(f"{path} is {image.format}, not PNG or PPM")
        return _as_levels(image)


def write_png(path: Path, pixels: np.ndarray) -> None:
    """Writes uint8 (H, W), (H, W, 3) or (H, W, 4) as a PNG."""
    pixels = np.asarray(pixels)
    if pixels.dtype != np.uint8:
        raise ValueError(f"write_png takes uint8 levels, not {pixels.dtype}")
    if not (pixels.ndim == 2 or (pixels.ndim == 3 and pixels.shape[2] in (3, 4))):
        raise ValueError(f"write_png takes (H, W), (H, W, 3) or (H, W, 4), not {pixels.shape}")
    Image.fromarray(pixels).save(Path(path), format="PNG")
