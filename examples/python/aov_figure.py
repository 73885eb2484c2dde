#!/usr/bin/env python3
"""A figure of the chapter's terms: the frame, then diffuse, specular, ambient and n.l as
phong computes them (renderer.aovs), side by side with matplotlib.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/aov_figure.py \
        --mesh builtin:teapot --size 320x240 --out terms.png
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import phong  # noqa: E402

PANELS = [("diffuse", "max(n·l, 0) sd ⊗ md"), ("specular", "max(r·v, 0)^sh ss ⊗ ms"),
          ("ambient", "sa ⊗ ma"), ("ndotl", "n·l (signed)")]


def figure(scene, width, height, renderer):
    colour = renderer.render(scene, width, height)
    terms = renderer.aovs(scene, [name for name, _ in PANELS], width, height)
    fig, axes = plt.subplots(1, len(PANELS) + 1, figsize=(3 * (len(PANELS) + 1), 3 * height / width + 0.6))
    axes[0].imshow(colour)
    axes[0].set_title("colour")
    for ax, (name, formula) in zip(axes[1:], PANELS):
        values = terms[name]
        if name == "ndotl":
            ax.imshow(np.where(values[..., 3] > 0, values[..., 0], np.nan), cmap="coolwarm", vmin=-1, vmax=1)
        else:
            rgb = values[..., :3]
            peak = float(rgb.max())
            if 0 < peak < 0.5:  # a faint term (ambient is sa·ma = 0.04): stretched to be seen
                rgb = rgb / peak
                formula += f"  (×{1 / peak:.0f})"
            ax.imshow(np.clip(rgb, 0, 1))
        ax.set_title(f"{name}\n{formula}", fontsize=9)
    for ax in axes:
        ax.axis("off")
    fig.tight_layout()
    return fig


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mesh", default="builtin:teapot")
    parser.add_argument("--size", default="320x240", help="WxH")
    parser.add_argument("--backend", default="auto", help="auto|gl|soft")
    parser.add_argument("--out", default="terms.png")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    scene = phong.load(args.mesh, aspect=width / height)
    figure(scene, width, height, phong.Renderer(args.backend)).savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
