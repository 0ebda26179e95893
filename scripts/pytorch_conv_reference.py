"""Reference values for uavnav-nn's image layers, computed with PyTorch autograd.

Writes crates/uavnav-nn/tests/fixtures/pytorch_cnn.json: for convolutions
of several geometries (stride, padding, kernel, channels), max pooling,
global average pooling and two whole encoders (one ending in global
average pooling, one in a flatten), the inputs, weights, an upstream
gradient dy, and PyTorch's outputs and gradients (of L = sum(y * dy)).

Maps are written channels last ([batch, h, w, c] flattened), the layout
uavnav-nn keeps; weights in PyTorch's own order ([out, in, kh, kw]).

Run:  python scripts/pytorch_conv_reference.py   (needs torch; not needed by the tests)
"""
import json
import pathlib

import torch
from torch import nn

torch.set_default_dtype(torch.float64)
torch.manual_seed(20261225)


def nhwc(t):
    """A [n, c, h, w] tensor as uavnav's flattened [n, h, w, c]."""
    return t.permute(0, 2, 3, 1).contiguous().flatten().tolist()


def flat(t):
    return t.detach().contiguous().flatten().tolist()


def conv_case(n, c, h, w, out, k, s, p):
    conv = nn.Conv2d(c, out, k, stride=s, padding=p)
    x = torch.randn(n, c, h, w, requires_grad=True)
    y = conv(x)
    dy = torch.randn_like(y)
    (y * dy).sum().backward()
    return {
        "input": [h, w, c], "batch": n, "c_out": out, "kernel": k, "stride": s, "padding": p,
        "x": nhwc(x.detach()), "weight": flat(conv.weight), "bias": flat(conv.bias),
        "y": nhwc(y.detach()), "dy": nhwc(dy),
        "d_weight": flat(conv.weight.grad), "d_bias": flat(conv.bias.grad), "dx": nhwc(x.grad),
    }


def pool_case(n, c, h, w, k):
    # Values far apart, so that no window has a tie finite differences could split.
    x = (torch.randperm(n * c * h * w).double().reshape(n, c, h, w) * 0.1).requires_grad_(True)
    y = nn.MaxPool2d(k)(x)
    dy = torch.randn_like(y)
    (y * dy).sum().backward()
    return {"input": [h, w, c], "batch": n, "k": k, "x": nhwc(x.detach()), "y": nhwc(y.detach()),
            "dy": nhwc(dy), "dx": nhwc(x.grad)}


def gap_case(n, c, h, w):
    x = torch.randn(n, c, h, w, requires_grad=True)
    y = nn.AdaptiveAvgPool2d(1)(x).flatten(1)
    dy = torch.randn_like(y)
    (y * dy).sum().backward()
    return {"input": [h, w, c], "batch": n, "x": nhwc(x.detach()), "y": flat(y), "dy": flat(dy), "dx": nhwc(x.grad)}


def encoder_case(h, w, stages, n=3):
    """stages as uavnav declares them; the equal nn.Sequential."""
    layers, c = [], 1
    for s in stages:
        if s["op"] == "conv":
            layers += [nn.Conv2d(c, s["channels"], s["kernel"], stride=s["stride"], padding=s["padding"]), nn.ReLU()]
            c = s["channels"]
        elif s["op"] == "max_pool":
            layers.append(nn.MaxPool2d(s["k"]))
        elif s["op"] == "gap":
            layers += [nn.AdaptiveAvgPool2d(1), nn.Flatten()]
        elif s["op"] == "flatten":
            # uavnav flattens channels last: (row, column, channel).
            class ChannelsLastFlatten(nn.Module):
                def forward(self, t):
                    return t.permute(0, 2, 3, 1).flatten(1)
            layers.append(ChannelsLastFlatten())
    net = nn.Sequential(*layers)
    # Depth-like inputs in [0, 1], as the env gives.
    x = torch.rand(n, 1, h, w)
    y = net(x)
    dy = torch.randn_like(y)
    (y * dy).sum().backward()
    params = {name: flat(p) for name, p in net.named_parameters()}
    grads = {name: flat(p.grad) for name, p in net.named_parameters()}
    return {"input": [h, w, 1], "batch": n, "stages": stages, "x": nhwc(x), "params": params,
            "y": flat(y), "dy": flat(dy), "grads": grads}


def conv(ch, k, s, p):
    return {"op": "conv", "channels": ch, "kernel": k, "stride": s, "padding": p}


fixture = {
    "conv": [
        conv_case(2, 1, 5, 7, 3, 3, 1, 1),
        conv_case(2, 3, 6, 8, 4, 3, 2, 1),
        conv_case(1, 2, 7, 9, 5, 5, 2, 0),
        conv_case(3, 2, 4, 4, 2, 2, 1, 0),
        conv_case(1, 4, 3, 5, 3, 3, 3, 2),
    ],
    "max_pool": [pool_case(2, 3, 5, 7, 2), pool_case(1, 2, 7, 9, 3)],
    "gap": [gap_case(2, 3, 3, 4)],
    "encoder": [
        encoder_case(12, 16, [conv(8, 3, 2, 1), conv(16, 3, 2, 1), conv(16, 3, 1, 1), {"op": "gap"}]),
        encoder_case(12, 16, [conv(4, 3, 1, 1), {"op": "max_pool", "k": 2}, conv(6, 3, 2, 1), {"op": "flatten"}]),
    ],
}

out = pathlib.Path(__file__).resolve().parent.parent / "crates/uavnav-nn/tests/fixtures/pytorch_cnn.json"
out.parent.mkdir(parents=True, exist_ok=True)
out.write_text(json.dumps(fixture))
print(f"wrote {out} ({out.stat().st_size} bytes)")
