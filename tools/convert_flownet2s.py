#!/usr/bin/python3
"""Convert FlowNet2-S weights to the PPCW file ppc's C++ critic loads (core/model/weights.h).

    tools/convert_flownet2s.py FlowNet2-S_checkpoint.pth.tar flownet2s.ppcw

The input is flownet2-pytorch's checkpoint: a pickled dict whose `state_dict` maps names such as
`conv1.0.weight` to tensors (a bare state dict, and a `module.` prefix from DataParallel, are
accepted too). The output lists every tensor as float32 under the same name:
    "PPCW0001" | uint32 count | count x {uint32 name_len | name | uint32 ndim | int64 dims | float32 data}
little-endian, C order. The C++ loader checks names and shapes against the critic.

`--synthetic-checkpoint OUT` writes a FlowNet2-S-shaped checkpoint of seeded random tensors (for
tests; no download needed).  Needs python3 and python3-torch (Debian).
"""
import argparse
import os
import struct
import sys

import torch

MAGIC = b"PPCW0001"


def flownet2s_shapes():
    """Name -> shape of FlowNet2-S's state_dict (FlowNetS, batchNorm=False, 6 input channels)."""
    shapes = {}
    convs = [("conv1", 6, 64, 7), ("conv2", 64, 128, 5), ("conv3", 128, 256, 5), ("conv3_1", 256, 256, 3),
             ("conv4", 256, 512, 3), ("conv4_1", 512, 512, 3), ("conv5", 512, 512, 3),
             ("conv5_1", 512, 512, 3), ("conv6", 512, 1024, 3), ("conv6_1", 1024, 1024, 3)]
    for name, cin, cout, k in convs:
        shapes[name + ".0.weight"] = (cout, cin, k, k)
        shapes[name + ".0.bias"] = (cout,)
    for name, cin, cout in [("deconv5", 1024, 512), ("deconv4", 1026, 256), ("deconv3", 770, 128),
                            ("deconv2", 386, 64)]:
        shapes[name + ".0.weight"] = (cin, cout, 4, 4)  # ConvTranspose2d: in x out x k x k
        shapes[name + ".0.bias"] = (cout,)
    for level, cin in [(6, 1024), (5, 1026), (4, 770), (3, 386), (2, 194)]:
        shapes["predict_flow%d.weight" % level] = (2, cin, 3, 3)
        shapes["predict_flow%d.bias" % level] = (2,)
    for a, b in [(6, 5), (5, 4), (4, 3), (3, 2)]:
        shapes["upsampled_flow%d_to_%d.weight" % (a, b)] = (2, 2, 4, 4)
    return shapes


def load_state_dict(path):
    checkpoint = torch.load(path, map_location="cpu")
    state = checkpoint.get("state_dict", checkpoint) if isinstance(checkpoint, dict) else None
    if not isinstance(state, dict):
        raise SystemExit("%s: expected a dict with 'state_dict' (FlowNet2-S_checkpoint.pth.tar)" % path)
    out = {}
    for name, tensor in state.items():
        if not torch.is_tensor(tensor):
            continue
        out[name[len("module."):] if name.startswith("module.") else name] = tensor
    return out


def write_ppcw(state, path):
    """Writes name -> tensor as PPCW, atomically (temporary name + rename)."""
    tmp = "%s.tmp.%d" % (path, os.getpid())
    with open(tmp, "wb") as f:
        f.write(MAGIC)
        f.write(struct.pack("<I", len(state)))
        for name, tensor in state.items():
            data = tensor.detach().to(torch.float32).contiguous().cpu()
            encoded = name.encode("utf-8")
            f.write(struct.pack("<I", len(encoded)))
            f.write(encoded)
            f.write(struct.pack("<I", data.dim()))
            f.write(struct.pack("<%dq" % data.dim(), *data.shape))
            f.write(data.numpy().astype("<f4").tobytes())
    os.replace(tmp, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("input", nargs="?", help="FlowNet2-S_checkpoint.pth.tar")
    parser.add_argument("output", nargs="?", help="output .ppcw file")
    parser.add_argument("--synthetic-checkpoint", metavar="OUT",
                        help="write a FlowNet2-S-shaped random checkpoint to OUT and exit")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    if args.synthetic_checkpoint:
        gen = torch.Generator().manual_seed(args.seed)
        state = {n: torch.randn(s, generator=gen) * 0.01 for n, s in flownet2s_shapes().items()}
        torch.save({"epoch": 0, "state_dict": state}, args.synthetic_checkpoint)
        return 0
    if not args.input or not args.output:
        parser.error("need INPUT and OUTPUT (or --synthetic-checkpoint OUT)")
    state = load_state_dict(args.input)
    expected = flownet2s_shapes()
    odd = [n for n in state if n not in expected or tuple(state[n].shape) != expected[n]]
    if odd:
        print("warning: not FlowNet2-S names/shapes (kept; the C++ loader decides): " + ", ".join(odd),
              file=sys.stderr)
    write_ppcw(state, args.output)
    print("wrote %d tensors to %s" % (len(state), args.output))
    return 0


if __name__ == "__main__":
    sys.exit(main())
