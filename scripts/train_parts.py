#!/usr/bin/python3
"""Trains the part network of issue 21 on a `silmocap training-set` folder and exports it for
solver/evidence/part_evidence.h (ONNX for OpenCV 4.6 and its <stem>.json description).

    scripts/train_parts --data out/parts_set --out data/models/parts [--epochs 24] [--minutes 85]

The network: a small U-Net (Conv-BatchNorm-ReLU, bilinear upsampling, concatenated skips) whose
first convolution has stride 2, so that its output grid is half the crop (64 x 64 for a 128 crop):
at full resolution it would not fit the 10 ms per frame of one core. Output: 11 part logits
(background and the 10 segments) and 15 joint heatmaps (Gaussian bumps of height 1).

Losses: cross-entropy of the part logits upsampled to the crop (bilinear, as the C++ side samples
them), with class weights 1/sqrt(frequency) so that a forearm counts against the background;
plus the heatmaps' squared error weighted 1 + 20 * target (the peak matters, the flat rest
little). Augmentation: a horizontal flip with left and right swapped (a mirrored person is a
person). Seeded, on the CPU, torch threads from --threads (2 by default: this machine's cores).

Writes into --out: parts.onnx, parts.json (the description the C++ side checks, with a reference
crop with PyTorch's output at 256 points and its 15 peaks, for the OpenCV-vs-PyTorch tests),
parts_reference_rgb.png (and parts_reference_silhouette.png with --input rgb+silhouette),
training_log.csv (the loss and validation curves) and MODEL.md (--note puts a paragraph on top).
Uses only Debian's python3-torch and python3-numpy.
"""

import argparse
import csv
import json
import math
import os
import struct
import sys
import time
import zlib

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

PART_NAMES = ["background", "head", "torso", "left_upper_arm", "left_lower_arm",
              "right_upper_arm", "right_lower_arm", "left_upper_leg", "left_lower_leg",
              "right_upper_leg", "right_lower_leg"]
JOINT_NAMES = ["head_top", "neck", "left_shoulder", "right_shoulder", "left_elbow", "right_elbow",
               "left_wrist", "right_wrist", "left_hip", "right_hip", "left_knee", "right_knee",
               "left_ankle", "right_ankle", "pelvis"]
# Left <-> right under a horizontal flip.
PART_FLIP = [0, 1, 2, 5, 6, 3, 4, 9, 10, 7, 8]
JOINT_FLIP = [0, 1, 3, 2, 5, 4, 7, 6, 9, 8, 11, 10, 13, 12, 14]
# The body orientation classes of core/orientation.h, in its enum's order, and their mirror
# images under a horizontal flip (yaw -> -yaw: left <-> right).
ORIENTATION_NAMES = ["left", "right", "backward-left", "backward-right", "forward-left",
                     "forward-right"]
ORIENTATION_FLIP = [1, 0, 3, 2, 5, 4]
# Weight of the orientation head's cross-entropy against the part loss's.
ORIENTATION_LOSS_WEIGHT = 0.5
# Limb parts by kind, left and right label, for the side-blind IoU.
MERGED = {"upper_arm": (3, 5), "lower_arm": (4, 6), "upper_leg": (7, 9), "lower_leg": (8, 10)}
HEATMAP_SIGMA_CROP_PX = 3.0
PCK_FRACTIONS = (0.05, 0.10)


# ---------------------------------------------------------------------------------------------
# Data


def load_split(data_dir, index, split, use_silhouette):
    images, labels, joints, vis, height, orient = [], [], [], [], [], []
    for clip in index["clips"]:
        if clip["split"] != split or clip["crops"] == 0:
            continue
        raw = np.fromfile(os.path.join(data_dir, clip["file"]), dtype=np.uint8)
        lay = clip["layout"]

        def part(name, dtype):
            spec = lay[name]
            count = int(np.prod(spec["shape"])) * np.dtype(dtype).itemsize
            return raw[spec["offset"]:spec["offset"] + count].view(dtype).reshape(spec["shape"])

        img = part("images", np.uint8)
        if not use_silhouette:
            img = img[..., :3]
        images.append(img)
        labels.append(part("labels", np.uint8))
        joints.append(part("joints", "<f4"))
        vis.append(part("visibility", np.uint8))
        height.append(np.asarray(clip["height_px"], dtype=np.float32))
        orient.append(np.asarray([ORIENTATION_NAMES.index(o) for o in clip["orientation"]],
                                 dtype=np.int64))
    if not images:
        sys.exit(f"train_parts: {data_dir}: no crops in split '{split}'")
    return {
        "images": np.ascontiguousarray(np.concatenate(images)),
        "labels": np.concatenate(labels),
        "joints": np.concatenate(joints),
        "vis": np.concatenate(vis),
        "height": np.concatenate(height),
        "orientation": np.concatenate(orient),
    }


def heatmap_targets(joints, vis, size, stride):
    """B x 15 x M x M Gaussian bumps at the joints inside the crop (vis 0 or 1), zero for those
    outside it (vis 2)."""
    m = size // stride
    centres = (torch.arange(m, dtype=torch.float32) + 0.5) * stride
    dx = centres.view(1, 1, 1, m) - joints[..., 0].view(*joints.shape[:2], 1, 1)
    dy = centres.view(1, 1, m, 1) - joints[..., 1].view(*joints.shape[:2], 1, 1)
    g = torch.exp(-(dx * dx + dy * dy) / (2 * HEATMAP_SIGMA_CROP_PX ** 2))
    return g * (vis != 2).float().view(*vis.shape, 1, 1)


def batch_tensors(data, idx, flip_mask=None):
    x = torch.from_numpy(data["images"][idx]).permute(0, 3, 1, 2).float()
    y = torch.from_numpy(data["labels"][idx]).long()
    j = torch.from_numpy(data["joints"][idx].copy())
    v = torch.from_numpy(data["vis"][idx]).long()
    o = torch.from_numpy(data["orientation"][idx].copy())
    if flip_mask is not None and flip_mask.any():
        f = flip_mask
        size = x.shape[-1]
        x[f] = torch.flip(x[f], dims=[3])
        y[f] = torch.tensor(PART_FLIP)[torch.flip(y[f], dims=[2])]
        jf = j[f][:, JOINT_FLIP]
        jf[..., 0] = size - jf[..., 0]
        j[f] = jf
        v[f] = v[f][:, JOINT_FLIP]
        o[f] = torch.tensor(ORIENTATION_FLIP)[o[f]]
    return x, y, j, v, o


# ---------------------------------------------------------------------------------------------
# Model


# The orientation head: channels after its 1x1 reduction, on the deepest level's grid (a 128
# crop at 1/16).
ORIENT_REDUCE = 16
ORIENT_GRID = 8


def cbr1(cin, cout):
    return nn.Sequential(nn.Conv2d(cin, cout, 1, bias=False), nn.BatchNorm2d(cout),
                         nn.ReLU(inplace=True))


def cbr(cin, cout, stride=1):
    return nn.Sequential(nn.Conv2d(cin, cout, 3, stride, 1, bias=False), nn.BatchNorm2d(cout),
                         nn.ReLU(inplace=True))


class PartNet(nn.Module):
    """Encoder at 1/2, 1/4, 1/8, 1/16 of the crop; decoder back to 1/2 with concatenated skips.
    A second head reads the body's orientation class from the deepest level: a 1x1 convolution
    to 16 channels keeps where each feature is (a face on one side of the head, the knees' bend),
    which a global pooling would lose, then two fully connected layers."""

    def __init__(self, in_channels, widths):
        super().__init__()
        c1, c2, c3, c4 = widths
        self.in_channels = in_channels
        self.enc1 = nn.Sequential(cbr(in_channels, c1, 2), cbr(c1, c1))
        self.enc2 = nn.Sequential(cbr(c1, c2, 2), cbr(c2, c2))
        self.enc3 = nn.Sequential(cbr(c2, c3, 2), cbr(c3, c3))
        self.enc4 = nn.Sequential(cbr(c3, c4, 2), cbr(c4, c4))
        self.dec3 = cbr(c4 + c3, c3)
        self.dec2 = cbr(c3 + c2, c2)
        self.dec1 = cbr(c2 + c1, c1)
        self.head = nn.Conv2d(c1, len(PART_NAMES) + len(JOINT_NAMES), 1)
        self.orient_reduce = cbr1(c4, ORIENT_REDUCE)
        self.orient_fc = nn.Sequential(nn.Flatten(), nn.Linear(ORIENT_REDUCE * ORIENT_GRID ** 2, 64),
                                       nn.ReLU(inplace=True), nn.Linear(64, len(ORIENTATION_NAMES)))

    def forward(self, x):
        x = x * (1.0 / 255.0) - 0.5  # the C++ side passes raw 0..255
        e1 = self.enc1(x)
        e2 = self.enc2(e1)
        e3 = self.enc3(e2)
        e4 = self.enc4(e3)

        def up(t):  # a static factor: OpenCV reads it as one Resize
            return F.interpolate(t, scale_factor=2.0, mode="bilinear", align_corners=False)

        d3 = self.dec3(torch.cat([up(e4), e3], 1))
        d2 = self.dec2(torch.cat([up(d3), e2], 1))
        d1 = self.dec1(torch.cat([up(d2), e1], 1))
        return self.head(d1), self.orient_fc(self.orient_reduce(e4))


def split_output(out):
    return out[:, :len(PART_NAMES)], out[:, len(PART_NAMES):]


def losses(model, x, y, j, v, o, class_weights):
    out, orient = model(x)
    logits, heat = split_output(out)
    size = x.shape[-1]
    up = F.interpolate(logits, size=(size, size), mode="bilinear", align_corners=False)
    part_loss = F.cross_entropy(up, y, weight=class_weights)
    target = heatmap_targets(j, v, size, size // heat.shape[-1])
    heat_loss = ((heat - target) ** 2 * (1.0 + 20.0 * target)).mean() * 10.0
    orient_loss = F.cross_entropy(orient, o) * ORIENTATION_LOSS_WEIGHT
    return part_loss, heat_loss, orient_loss, up, heat, orient


# ---------------------------------------------------------------------------------------------
# Validation


def peaks(heat, stride):
    """Sub-cell maxima of B x J x M x M heatmaps (a parabola through the neighbours, as the C++
    side), in crop pixels."""
    heat = heat.contiguous()
    b, jn, m, _ = heat.shape
    flat = heat.view(b, jn, -1)
    best = flat.argmax(-1)
    yy, xx = best // m, best % m
    def at(dx, dy):
        return heat.view(b * jn, m, m)[torch.arange(b * jn), (yy.view(-1) + dy).clamp(0, m - 1),
                                       (xx.view(-1) + dx).clamp(0, m - 1)].view(b, jn)
    c = at(0, 0)
    def vertex(a, cc):
        curv = a - 2 * c + cc
        return torch.where(curv < 0, (0.5 * (a - cc) / curv.clamp(max=-1e-12)).clamp(-0.5, 0.5),
                           torch.zeros_like(c))
    px = (xx.float() + 0.5 + vertex(at(-1, 0), at(1, 0))) * stride
    py = (yy.float() + 0.5 + vertex(at(0, -1), at(0, 1))) * stride
    return torch.stack([px, py], -1), c


@torch.no_grad()
def evaluate(model, data, class_weights, batch=32):
    model.eval()
    n = len(data["images"])
    inter = np.zeros(len(PART_NAMES))
    union = np.zeros(len(PART_NAMES))
    inter_m = {name: 0 for name in MERGED}
    union_m = {name: 0 for name in MERGED}
    part_sum = heat_sum = orient_sum = 0.0
    orient_right = 0
    confusion = np.zeros((len(ORIENTATION_NAMES), len(ORIENTATION_NAMES)), dtype=np.int64)
    errors = {0: [], 1: []}  # joint error / height, by visibility
    for s in range(0, n, batch):
        idx = np.arange(s, min(n, s + batch))
        x, y, j, v, o = batch_tensors(data, idx)
        pl, hl, ol, up, heat, orient = losses(model, x, y, j, v, o, class_weights)
        part_sum += pl.item() * len(idx)
        heat_sum += hl.item() * len(idx)
        orient_sum += ol.item() * len(idx)
        guess = orient.argmax(1)
        orient_right += (guess == o).sum().item()
        for t, g in zip(o.tolist(), guess.tolist()):
            confusion[t, g] += 1
        pred = up.argmax(1)
        for k in range(len(PART_NAMES)):
            a, b = pred == k, y == k
            inter[k] += (a & b).sum().item()
            union[k] += (a | b).sum().item()
        for name, (left, right) in MERGED.items():
            a = (pred == left) | (pred == right)
            b = (y == left) | (y == right)
            inter_m[name] += (a & b).sum().item()
            union_m[name] += (a | b).sum().item()
        stride = x.shape[-1] // heat.shape[-1]
        p, _ = peaks(heat, stride)
        err = (p - j).norm(dim=-1) / torch.from_numpy(data["height"][idx]).view(-1, 1)
        for flag in (0, 1):
            errors[flag].append(err[v == flag].numpy())
    model.train()
    iou = inter / np.maximum(union, 1)
    # Facing: the front (forward-*) against the back (backward-*) where the truth is either.
    front, back = [4, 5], [2, 3]
    fb_total = confusion[np.ix_(front + back, front + back)].sum()
    fb_right = confusion[np.ix_(front, front)].sum() + confusion[np.ix_(back, back)].sum()
    result = {"val_part_loss": part_sum / n, "val_heat_loss": heat_sum / n,
              "val_orientation_loss": orient_sum / n, "val_orientation_acc": orient_right / n,
              "val_front_back_acc": float(fb_right / max(fb_total, 1)),
              "orientation_confusion": confusion.tolist(),
              "val_miou": float(iou[1:].mean()), "iou": {PART_NAMES[k]: float(iou[k])
                                                         for k in range(len(PART_NAMES))}}
    # The same with left and right taken as one part: how much of the error is the side.
    result["iou_sides_merged"] = {
        name: float((inter_m[name]) / max(union_m[name], 1)) for name in MERGED}
    for flag, name in ((1, "visible"), (0, "occluded")):
        e = np.concatenate(errors[flag]) if errors[flag] else np.zeros(0)
        result[f"{name}_joints"] = int(e.size)
        result[f"{name}_median_err_pct_height"] = float(np.median(e) * 100) if e.size else math.nan
        for a in PCK_FRACTIONS:
            result[f"{name}_pck{int(a * 100)}"] = float((e < a).mean()) if e.size else math.nan
    return result


# ---------------------------------------------------------------------------------------------
# Export


def write_png(path, pixels):
    """8-bit gray (H x W) or RGB (H x W x 3) PNG with zlib alone."""
    h, w = pixels.shape[:2]
    colour = 2 if pixels.ndim == 3 else 0
    raw = b"".join(b"\x00" + pixels[r].tobytes() for r in range(h))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    with open(path + ".tmp", "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, colour, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    os.replace(path + ".tmp", path)


def write_text(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def export_onnx(model, channels, size, path):
    """ONNX opset 11 with BatchNorm folded into the convolutions. PyTorch 1.13 replaces equal
    initializers by Identity nodes over one copy, which OpenCV 4.6's importer rejects ("Identity:
    inputs.size()"), so that pass is switched off for the export."""
    model.eval()
    dedup = torch._C._jit_pass_onnx_deduplicate_initializers
    torch._C._jit_pass_onnx_deduplicate_initializers = lambda graph, params, training: params
    try:
        torch.onnx.export(model, torch.zeros(1, channels, size, size), path + ".tmp",
                          opset_version=11, input_names=["crop"],
                          output_names=["maps", "orientation"],
                          do_constant_folding=True)
    finally:
        torch._C._jit_pass_onnx_deduplicate_initializers = dedup
    os.replace(path + ".tmp", path)


def reference_peaks(out, size):
    """[x, y, confidence] per joint of one crop's output (crop pixels): what the C++ side's peaks
    must match on the reference crop."""
    heat = out[len(PART_NAMES):].unsqueeze(0)
    p, c = peaks(heat, size // heat.shape[-1])
    return [[float(p[0, j, 0]), float(p[0, j, 1]), float(c[0, j])] for j in range(len(JOINT_NAMES))]


def export(model, args, index, val, summary):
    model.eval()
    size = val["images"].shape[1]
    channels = val["images"].shape[3]
    export_onnx(model, channels, size, os.path.join(args.out, "parts.onnx"))
    # The reference: the first validation crop and PyTorch's output at 256 seeded points.
    crop = val["images"][0]
    write_png(os.path.join(args.out, "parts_reference_rgb.png"), np.ascontiguousarray(crop[..., :3]))
    ref = {"rgb": "parts_reference_rgb.png"}
    if channels == 4:
        write_png(os.path.join(args.out, "parts_reference_silhouette.png"),
                  np.ascontiguousarray(crop[..., 3]))
        ref["silhouette"] = "parts_reference_silhouette.png"
    with torch.no_grad():
        out, orient = model(torch.from_numpy(crop).permute(2, 0, 1).float().unsqueeze(0))
        out = out[0]
    probs = torch.softmax(out[:len(PART_NAMES)], 0)
    maps = torch.cat([probs, out[len(PART_NAMES):]], 0).numpy()
    m = maps.shape[-1]
    rng = np.random.default_rng(args.seed)
    samples = []
    for _ in range(256):
        c, yy, xx = int(rng.integers(maps.shape[0])), int(rng.integers(m)), int(rng.integers(m))
        samples.append([c, yy, xx, float(maps[c, yy, xx])])
    ref["samples"] = samples
    ref["peaks"] = reference_peaks(out, size)
    ref["orientation"] = [float(p) for p in torch.softmax(orient[0], 0)]
    description = {
        "format": "silmocap-part-evidence-model",
        "version": 2,
        "input": {"size_px": size, "channels": ["r", "g", "b", "silhouette"][:channels],
                  "crop_margin": index["crop"]["margin"], "values": "0..255, planar, 1 x C x S x S"},
        "output": {"map_size": m, "parts": PART_NAMES, "joints": JOINT_NAMES,
                   "layout": "1 x 26 x M x M: 11 part logits, then 15 joint heatmaps",
                   "heatmap_sigma_crop_px": HEATMAP_SIGMA_CROP_PX,
                   "orientations": ORIENTATION_NAMES,
                   "orientation_layout": "second output `orientation`, 1 x 6 logits"},
        "training": summary,
        "reference": ref,
    }
    write_text(os.path.join(args.out, "parts.json"), json.dumps(description, indent=1) + "\n")


def model_md(args, index, summary, final):
    crop = index["crop"]
    iou_rows = "\n".join(f"| {k} | {v:.3f} |" for k, v in final["iou"].items())
    merged_rows = ", ".join(f"{k} {v:.3f}" for k, v in final["iou_sides_merged"].items())
    recipe = index["recipe"].rstrip("\n")
    channels = ", ".join(crop["channels"][:summary["input_channels"]])
    splits = index["splits"]
    note = f"{args.note}\n\n" if args.note else ""
    joints = "\n".join(
        f"| {name} | {final[name + '_joints']} | {final[name + '_median_err_pct_height']:.2f}% | "
        f"{final[name + '_pck5']:.3f} | {final[name + '_pck10']:.3f} |"
        for name in ("visible", "occluded"))
    orient_rows = "\n".join(
        f"| {ORIENTATION_NAMES[t]} | " + " | ".join(str(c) for c in row) + " |"
        for t, row in enumerate(final["orientation_confusion"]))
    return f"""# The part network (issue 21)

{note}`parts.onnx` and `parts.json` (its description: the crop, the part and joint order, a reference
crop with PyTorch's output) are read by `solver/evidence/part_evidence.h`.

- **Network:** a U-Net of {summary['parameters']:,} parameters, widths {summary['widths']} at 1/2, 1/4,
  1/8 and 1/16 of the crop (the first convolution has stride 2), Conv-BatchNorm-ReLU, bilinear
  upsampling, concatenated skips; ONNX opset 11.
- **Input:** the {crop['size_px']}x{crop['size_px']} crop around the solver's silhouette box (margin
  {crop['margin']} of its larger side), channels {channels}, values 0..255.
- **Output:** on a {summary['map_size']}x{summary['map_size']} grid, 11 part logits (background and
  the 10 segments) and 15 joint heatmaps (Gaussian bumps of sigma {HEATMAP_SIGMA_CROP_PX} crop px);
  a second output, 6 logits of the body's orientation class, from the 1/16 level (a 1x1
  convolution to {ORIENT_REDUCE} channels, then fully connected layers of 64 and 6).

## Data

`silmocap training-set {index['recipe_path']} --out DIR` (seed {index['seed']}): {splits['train']['crops']}
training crops from {splits['train']['clips']} clips; {splits['validation']['crops']} validation crops
from {splits['validation']['clips']} clips of motions held out of training. Poses from the
benchmark's DEV clips only. The recipe, verbatim:

```yaml
{recipe}
```

## Training

```sh
{summary['command']}
```

{summary['steps']} steps of {summary['batch']} crops ({summary['epochs_done']:.2f} epochs) in
{summary['minutes']:.1f} min on {summary['threads']} torch threads, {summary['crops_per_s']:.1f} crops/s
with the validation passes ({summary['load']} on this machine at the end). Seed {summary['seed']}.
Curves: `training_log.csv` (train losses, smoothed, every {args.log_every} steps; validation every
{args.val_every} steps).

Final losses: train part {summary['train_part_loss']:.4f}, heatmap {summary['train_heat_loss']:.4f},
orientation {summary['train_orientation_loss']:.4f}; validation part {final['val_part_loss']:.4f},
heatmap {final['val_heat_loss']:.4f}, orientation {final['val_orientation_loss']:.4f}.

## Validation (the held-back clips)

Part IoU: the argmax of the logits upsampled to the crop, against the renderer's labels.

| part | IoU |
|---|---:|
{iou_rows}
| mean of the 10 parts | {final['val_miou']:.3f} |

With left and right taken as one part (how much of the error is the side): {merged_rows}.

Joints: the heatmap's sub-cell peak against the true joint, in % of the body's height (PCK@5%:
the fraction within 5% of it).

| joints | count | median error | PCK@5% | PCK@10% |
|---|---:|---:|---:|---:|
{joints}

Orientation (the second head, core/orientation.h's six classes): {final['val_orientation_acc']:.3f} of
the validation crops in the true class; the front told from the back on
{final['val_front_back_acc']:.3f} of those whose truth is a forward or backward class. Confusion
(rows the truth, columns the guess):

| truth \\ guess | {' | '.join(ORIENTATION_NAMES)} |
|---|{'---:|' * len(ORIENTATION_NAMES)}
{orient_rows}

## Retraining

Any machine with Debian 12 remakes it: `build/silmocap training-set` with the recipe above, then
the training command. The data set is byte-identical for the same recipe and seed, and on one
machine the training is too (seeded, a fixed thread count); on another machine PyTorch's kernels
may sum in another order, so a retrained model scores the same within noise but not bit for bit.
"""


# ---------------------------------------------------------------------------------------------
# Training


def val_columns(r):
    return [f"{r['val_part_loss']:.5f}", f"{r['val_heat_loss']:.5f}", f"{r['val_miou']:.4f}",
            f"{r['visible_pck5']:.4f}", f"{r['visible_median_err_pct_height']:.3f}",
            f"{r['val_orientation_loss']:.5f}", f"{r['val_orientation_acc']:.4f}"]


def machine_load():
    try:
        return "load average " + " ".join(f"{x:.1f}" for x in os.getloadavg())
    except OSError:
        return "unknown"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", required=True, help="a `silmocap training-set` folder")
    ap.add_argument("--out", required=True, help="model folder (e.g. data/models/parts)")
    ap.add_argument("--input", choices=["rgb", "rgb+silhouette"], default="rgb",
                    help="the crop alone, or with the solver's silhouette as a 4th channel")
    # The defaults are the committed model's recipe (data/models/parts/MODEL.md).
    ap.add_argument("--widths", default="16,32,64,128", help="channels at 1/2, 1/4, 1/8, 1/16")
    ap.add_argument("--epochs", type=float, default=24.0)
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--lr", type=float, default=3e-3)
    ap.add_argument("--minutes", type=float, default=85.0, help="stop training after this long")
    ap.add_argument("--seed", type=int, default=21)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--log-every", type=int, default=10)
    ap.add_argument("--val-every", type=int, default=100)
    ap.add_argument("--val-limit", type=int, default=0, help="validate on at most this many crops (0 = all)")
    ap.add_argument("--checkpoint", default="", help="also save the PyTorch weights here (.pt)")
    ap.add_argument("--note", default="", help="a paragraph for the top of MODEL.md")
    ap.add_argument("--init", default="", help="start from these PyTorch weights (.pt)")
    args = ap.parse_args()

    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    with open(os.path.join(args.data, "index.json")) as f:
        index = json.load(f)
    if index.get("format") != "silmocap-parts-training-set":
        sys.exit(f"train_parts: {args.data}/index.json: not a silmocap training set")
    use_sil = args.input == "rgb+silhouette"
    if use_sil and len(index["crop"]["channels"]) != 4:
        sys.exit(f"train_parts: {args.data}: made without the silhouette channel (--input rgb)")
    train = load_split(args.data, index, "train", use_sil)
    val = load_split(args.data, index, "validation", use_sil)
    if args.val_limit:
        keep = np.sort(rng.permutation(len(val["images"]))[:args.val_limit])
        val = {k: v[keep] for k, v in val.items()}
    n = len(train["images"])
    print(f"train_parts: {n} training crops, {len(val['images'])} validation crops", flush=True)

    freq = np.bincount(train["labels"].ravel(), minlength=len(PART_NAMES)).astype(np.float64)
    w = 1.0 / np.sqrt(np.maximum(freq / freq.sum(), 1e-6))
    class_weights = torch.tensor(w / w.mean(), dtype=torch.float32)

    widths = [int(c) for c in args.widths.split(",")]
    model = PartNet(train["images"].shape[3], widths)
    if args.init:
        model.load_state_dict(torch.load(args.init))
    params = sum(p.numel() for p in model.parameters())
    steps_per_epoch = max(1, n // args.batch)
    total_steps = max(1, int(args.epochs * steps_per_epoch))
    opt = torch.optim.AdamW(model.parameters(), lr=args.lr, weight_decay=1e-4)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=args.lr, total_steps=total_steps,
                                                pct_start=0.1)
    os.makedirs(args.out, exist_ok=True)
    log_path = os.path.join(args.out, "training_log.csv")
    log = open(log_path + ".tmp", "w", newline="")
    writer = csv.writer(log)
    writer.writerow(["step", "epoch", "minutes", "lr", "train_part_loss", "train_heat_loss",
                     "train_orientation_loss", "val_part_loss", "val_heat_loss", "val_miou",
                     "val_visible_pck5", "val_visible_median_err_pct_height",
                     "val_orientation_loss", "val_orientation_acc"])
    start = time.time()
    order = rng.permutation(n)
    pos = 0
    run_part = run_heat = run_orient = 0.0
    step = 0
    print(f"train_parts: {params} parameters, {total_steps} steps of {args.batch}", flush=True)
    while step < total_steps and (time.time() - start) < args.minutes * 60:
        if pos + args.batch > n:
            order, pos = rng.permutation(n), 0
        idx = np.sort(order[pos:pos + args.batch])
        pos += args.batch
        flips = torch.from_numpy(rng.random(len(idx)) < 0.5)
        x, y, j, v, o = batch_tensors(train, idx, flips)
        pl, hl, ol, _, _, _ = losses(model, x, y, j, v, o, class_weights)
        opt.zero_grad()
        (pl + hl + ol).backward()
        opt.step()
        sched.step()
        step += 1
        run_part = 0.9 * run_part + 0.1 * pl.item() if step > 1 else pl.item()
        run_heat = 0.9 * run_heat + 0.1 * hl.item() if step > 1 else hl.item()
        run_orient = 0.9 * run_orient + 0.1 * ol.item() if step > 1 else ol.item()
        minutes = (time.time() - start) / 60
        row = [step, f"{step / steps_per_epoch:.3f}", f"{minutes:.2f}", f"{sched.get_last_lr()[0]:.6f}",
               f"{run_part:.5f}", f"{run_heat:.5f}", f"{run_orient:.5f}", "", "", "", "", "", "", ""]
        if step % args.val_every == 0 or step == total_steps:
            r = evaluate(model, val, class_weights)
            row[7:] = val_columns(r)
            print(f"step {step} ({minutes:.1f} min): train part {run_part:.4f} heat {run_heat:.4f} "
                  f"orientation {run_orient:.4f}; val part {r['val_part_loss']:.4f} "
                  f"mIoU {r['val_miou']:.3f} PCK@5% {r['visible_pck5']:.3f} "
                  f"orientation {r['val_orientation_acc']:.3f}", flush=True)
        if step % args.log_every == 0 or row[7]:
            writer.writerow(row)
            log.flush()
    train_minutes = (time.time() - start) / 60
    final = evaluate(model, val, class_weights)
    writer.writerow([step, f"{step / steps_per_epoch:.3f}", f"{train_minutes:.2f}", "", f"{run_part:.5f}",
                     f"{run_heat:.5f}", f"{run_orient:.5f}"] + val_columns(final))
    log.close()
    os.replace(log_path + ".tmp", log_path)
    summary = {
        "command": "scripts/train_parts " + " ".join(sys.argv[1:]),
        "parameters": params, "widths": widths, "input_channels": train["images"].shape[3],
        "map_size": train["images"].shape[1] // 2, "steps": step, "batch": args.batch,
        "epochs_done": step / steps_per_epoch, "minutes": train_minutes, "threads": args.threads,
        "crops_per_s": step * args.batch / max(1e-9, train_minutes * 60), "load": machine_load(),
        "seed": args.seed, "train_part_loss": run_part, "train_heat_loss": run_heat,
        "train_orientation_loss": run_orient,
        "train_crops": n, "validation_crops": len(val["images"]),
        "data_seed": index["seed"], "data_recipe": index["recipe_path"],
        "validation": final,
    }
    if args.checkpoint:
        torch.save(model.state_dict(), args.checkpoint + ".tmp")
        os.replace(args.checkpoint + ".tmp", args.checkpoint)
    export(model, args, index, val, summary)
    write_text(os.path.join(args.out, "MODEL.md"), model_md(args, index, summary, final))
    print(json.dumps({k: v for k, v in summary.items() if k != "validation"}, indent=1))
    print(json.dumps(final, indent=1))


if __name__ == "__main__":
    main()
