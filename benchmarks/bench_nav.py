"""Navigation policy speed on one CPU core: crop + CNN (onnxruntime) at batch 1.

The bar (issue 5): ≥ 1,000 crops/s batch-1 with onnxruntime: the network as ``cnn-argmax``
runs it, and its mirrored reading as ``cnn-mirror`` runs it (the crop and its mirror image in
one call of batch 2). SPEC §8: policy + executor step ≥ 200 Hz on one core (the ``cnn`` policy
as trials run it: the crop turned to the hallway axis, a second network call while a side branch
is still ahead). Baselines in the same process: the same network in torch eager and the
geometric (ray-casting) policy.
"""

from __future__ import annotations

import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np

from benchmarks.common import per_second, report_ratio
from dialnav.data.nav.scene import Hall, draw_halls
from dialnav.nav import DEFAULT_MODEL, CnnPolicy, GeometricPolicy, crop_grid
from dialnav.nav.cnn import ARGMAX, MIRROR_ARGMAX
from dialnav.plan import Command
from dialnav.types import Pose2D


def _model(tmp: Path) -> tuple[Path, str]:
    if DEFAULT_MODEL.is_file():
        return DEFAULT_MODEL, "shipped"
    from dialnav.train.nav import ModelArgs, build_model, export_model

    args = ModelArgs()
    return export_model(build_model(args), args, {}, tmp / "random.onnx"), "random weights"


def main() -> None:
    """Print crops per second of each stage and the ratios against the baselines."""
    import torch

    torch.set_num_threads(1)
    grid = draw_halls(
        [Hall(0, 0, 40, 0, 2.0), Hall(20, -15, 20, 15, 2.4), Hall(35, 0, 35, 12, 1.8)]
    )
    pose = Pose2D(18.3, 0.2, 0.1)
    command = Command.from_name("int-L_left")
    with tempfile.TemporaryDirectory() as tmp:
        path, what = _model(Path(tmp))
        cnn = CnnPolicy.load(path, threads=1, decision=ARGMAX)
        mirror = CnnPolicy.load(path, threads=1, decision=MIRROR_ARGMAX)
        policy = CnnPolicy.load(path, threads=1)  # as trials run it
        mirrored = CnnPolicy.load(path, threads=1, decision=replace(policy.decision, mirror=True))
        geometric = GeometricPolicy()
        crop = crop_grid(grid, pose, cnn.crop_config)
        print(f"model: {path.name} ({what}, {path.stat().st_size / 1e6:.2f} MB); 1 thread")
        print(f"cnn policy decision: {policy.decision}")

        crop_rate = per_second(lambda: crop_grid(grid, pose, cnn.crop_config))
        cnn_rate = per_second(lambda: cnn.predict(crop, command))
        mirror_rate = per_second(lambda: mirror.predict(crop, command))
        step_rate = per_second(
            lambda: policy.predict(crop_grid(grid, pose, cnn.crop_config), command)
        )
        mirrored_step_rate = per_second(
            lambda: mirrored.predict(crop_grid(grid, pose, cnn.crop_config), command)
        )
        geo_rate = per_second(lambda: geometric.predict(crop, command))

        from dialnav.train.nav import ModelArgs, build_model

        net = build_model(ModelArgs()).eval()
        x = torch.from_numpy(crop[None].copy())
        onehot = torch.zeros(1, 10)
        onehot[0, command.index] = 1.0

        def eager() -> None:
            with torch.no_grad():
                net(x, onehot)

        eager_rate = per_second(eager)
        batch = np.repeat(crop[None], 64, axis=0)
        batch_rate = 64 * per_second(lambda: cnn.predict_batch(batch, [command] * 64))

    print(f"crop_grid 64×64 @ 0.2 m: {crop_rate:,.0f} crops/s")
    report_ratio("CNN onnxruntime batch 1", cnn_rate, eager_rate, "crops/s")
    report_ratio("crop + CNN policy step vs the 200 Hz bar", step_rate, 200.0, "Hz")
    report_ratio(
        "the same with the mirrored reading vs the 200 Hz bar", mirrored_step_rate, 200.0, "Hz"
    )
    report_ratio("CNN onnxruntime batch 1 vs the 1,000/s bar", cnn_rate, 1000.0, "crops/s")
    report_ratio("CNN mirrored reading vs the 1,000/s bar", mirror_rate, 1000.0, "crops/s")
    report_ratio("CNN mirrored reading vs plain", mirror_rate, cnn_rate, "crops/s")
    report_ratio("CNN vs geometric policy", cnn_rate, geo_rate, "crops/s")
    report_ratio("CNN onnxruntime batch 64 vs batch 1", batch_rate, cnn_rate, "crops/s")


if __name__ == "__main__":
    main()
