"""Camera post-process applied to the Filmic-mapped render (numpy only): auto levels, auto
exposure, white balance, vignetting, a random tone curve and signal-dependent sensor noise.
docs/photoreal.md lists the ranges."""
import numpy as np


def apply(img, rng):
    """img: H x W x 3 float in [0, 1] (display-referred, Filmic). Returns (uint8 image, params)."""
    h, w, _ = img.shape
    weights = np.array([0.2126, 0.7152, 0.0722])
    lum = img @ weights
    # auto levels, as a camera's processing would: black point at a share of the 0.5th
    # luminance percentile (Filmic lifts the blacks), white point at the 99.8th
    black = rng.uniform(0.7, 1.0) * float(np.percentile(lum, 0.5))
    white = max(float(np.percentile(lum, 99.8)), black + 0.3)
    x = np.clip((img - black) / (white - black), 0.0, 1.0)
    target = rng.uniform(0.3, 0.45)
    gain = float(np.clip(target / max(float(np.mean(x @ weights)), 1e-3), 0.7, 1.4))
    wb = rng.uniform(0.94, 1.06, 3)
    x = x * gain * wb
    yy, xx = np.mgrid[0:h, 0:w]
    r2 = ((xx - (w - 1) / 2) ** 2 + (yy - (h - 1) / 2) ** 2) / ((w / 2) ** 2 + (h / 2) ** 2)
    vignette = rng.uniform(0.0, 0.35)
    x = x * (1.0 - vignette * r2)[:, :, None]
    gamma, s_curve = rng.uniform(0.85, 1.15), rng.uniform(0.0, 0.4)
    x = np.clip(x, 0.0, 1.0) ** gamma
    x = (1.0 - s_curve) * x + s_curve * x * x * (3.0 - 2.0 * x)
    shot, read = rng.uniform(1e-4, 1e-3), rng.uniform(1e-6, 3e-5)
    x = x + rng.normal(0.0, 1.0, x.shape) * np.sqrt(shot * x + read)
    out = np.clip(np.rint(x * 255.0), 0, 255).astype(np.uint8)
    params = {"black": black, "white": white, "gain": gain,
              "white_balance": wb.round(4).tolist(), "vignette": vignette,
              "gamma": gamma, "s_curve": s_curve, "shot_noise": shot, "read_noise": read}
    return out, params
