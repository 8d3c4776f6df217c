#!/usr/bin/python3
"""Training throughput of the one-shot model in PyTorch (Debian's python3-torch), for
comparison with the C++ trainer (bench_train, same config, same synthetic batch shapes).

The model mirrors src/ssosil_learning/model/src/*.cpp layer by layer, with the same parameter
names, so the parameter list of the C++ model (bench_train --dump-params) can be compared
name by name (--cxx-params):
  FrameEncoder  5 3x3 convs (padding 1, the config's strides), x - 0.5 input centring,
                channels-last, FiLM h*(1+g)+b on the last 3
                convs in the policy pass only (conv_film), flatten, linear, ReLU
  DemoEncoder   final_frame: linear of the last token's feature; transformer /
                compositional: in_proj, sinusoidal positions, class token per segment,
                post-norm TransformerEncoder (ReLU FFN 2*d_model, dropout 0), padding mask,
                LayerNorm, one head per segment; unit z, [z1, z2] / sqrt(2)
  FilmPolicy    input + GELU, residual FiLM blocks h += GELU(W h * (1 + g) + b), head (tanh
                for continuous actions); z rescaled by sqrt(E) for the policy pass
  projection    linear E -> E (the self-supervised head)
One training step, as Trainer::doStep: one embedding pass over every demo of the step (the
conditioning demos a, then the self-supervised views when that loss is on), the policy pass
on demo b's states conditioned on z(a), imitation loss (MSE on clipped actions / cross-
entropy) + weight * supervised InfoNCE over the batch's z(a) (+ NT-Xent on the projected
views), zero_grad, backward, clip_grad_norm_, Adam with the config's lr schedule. Batches are
gathered each step from a uint8 frame buffer (stacked frames, HWC -> CHW, / 255) like
TensorBuilder does.

Prints key=value lines: params, flops_step (forward MACs of every Conv2d/Linear call counted
with forward hooks from the actual tensors, plus the attention matmuls, x2 for FLOPs, x3 for
forward + backward), it_per_s, samples_per_s, gflops.
"""

import argparse
import math
import os
import random
import sys
import time

import torch
import torch.nn as nn
import yaml

# Beside this script, whose directory python3 puts first on sys.path.
from train_bench_model import OneShotModel, imitation_loss, info_nce, self_supervised_info_nce

MODEL_DEFAULTS = dict(frame_stack=2, image_size=0, conv_channels=[32, 64, 64, 128, 128],
                      conv_strides=[2, 2, 2, 1, 1], feature_dim=128, embedding_dim=64,
                      hidden=128, film_blocks=3, conv_film=False, shared_frame_encoder=True,
                      input_scale=1.0, film_zero_init=False, conditioning="demo",
                      demo_encoder="final_frame", transformer_layers=2,
                      transformer_heads=2, d_model=64, max_demo_frames=0, status_rows=2)
LOSS_DEFAULTS = dict(imitation=True, contrastive_weight=10.0, temperature=0.1,
                     self_supervised_weight=0.0, pseudo_pair_weight=0.5,
                     augment_labelled=False)
OPTIM_DEFAULTS = dict(batch_size=64, pairs_per_task=2, samples_per_pair=1, ssl_batch_size=32,
                      pseudo_batch_size=32, lr=1e-3, warmup_steps=4000, cosine_decay=False,
                      min_lr_ratio=0.0, grad_clip_norm=0.0, weight_decay=0.0)
# tasks, default image side, action dim, discrete, default frames per demo (as bench_train)
ENVS = {"pointmass": (10, 64, 2, False, 51), "pinpad": (30, 16, 1, True, 19)}
NUM_CLASSES = 5


def load_config(path, overrides):
    with open(path) as f:
        raw = yaml.safe_load(f)
    cfg = {"env": raw.get("env", "pointmass"), "seed": raw.get("seed", 0),
           "steps": raw.get("steps", 200000), "precision": raw.get("precision", "fp32")}
    for section, defaults in (("model", MODEL_DEFAULTS), ("loss", LOSS_DEFAULTS),
                              ("optim", OPTIM_DEFAULTS)):
        merged = dict(defaults)
        for k, v in (raw.get(section) or {}).items():
            if k == "augment":
                continue
            if k not in defaults:
                sys.exit(f"train_bench.py: unknown key {section}.{k}")
            merged[k] = v
        cfg[section] = merged
    for o in overrides:
        key, _, value = o.partition("=")
        if key == "precision":
            cfg["precision"] = value
            continue
        section, _, name = key.partition(".")
        if section not in ("model", "loss", "optim") or name not in cfg[section]:
            sys.exit(f"train_bench.py: cannot override '{key}'")
        cfg[section][name] = yaml.safe_load(value)
    # The twin draws no crops or flips (loss.augment is ignored above, as it only changes the
    # views' pixels); augmenting the labelled demos too would make the C++ side do work this
    # side does not, so such a config is refused rather than compared unevenly.
    if cfg["loss"]["augment_labelled"]:
        sys.exit("train_bench.py: loss.augment_labelled=true is not modelled here; "
                 "benchmark with --set loss.augment_labelled=false")
    return cfg


# ---------------------------------------------------------------- synthetic data + batches

def evenly_spaced(count, mx):
    if mx == 1:  # the segment's end: where the agent got to (as batch_tensors.cpp)
        return [count - 1]
    if mx <= 0 or count <= mx:
        return list(range(count))
    return [int(round(i * (count - 1) / (mx - 1))) for i in range(mx)]


class Batches:
    """Synthetic demos shaped like bench_train's (random frames; pinpad status bar changes
    at `press`), and per-step batch building like BatchSampler + TensorBuilder."""

    def __init__(self, cfg, size, frames, press, demos_per_task, seed):
        tasks, _, action_dim, discrete, _ = ENVS[cfg["env"]]
        m = cfg["model"]
        g = torch.Generator().manual_seed(seed)
        self.num_tasks, self.discrete, self.k = tasks, discrete, m["frame_stack"]
        n_eps = tasks * demos_per_task
        self.pixels = torch.randint(0, 256, (n_eps, frames, size, size, 3), dtype=torch.uint8,
                                    generator=g)
        if discrete and m["status_rows"] > 0:
            self.pixels[:, :press, size - m["status_rows"]:] = 0
            self.pixels[:, press:, size - m["status_rows"]:] = 255
        if discrete:
            self.actions = torch.randint(0, NUM_CLASSES, (n_eps, frames - 1), generator=g)
        else:
            self.actions = torch.rand((n_eps, frames - 1, action_dim), generator=g) * 2 - 1
        self.frames, self.demos_per_task = frames, demos_per_task
        kind = m["demo_encoder"]
        if kind == "final_frame":
            self.token_frames = [[frames - 1]]
        elif kind == "transformer":
            self.token_frames = [evenly_spaced(frames, m["max_demo_frames"])]
        else:  # first status change = press (status rows differ from frame 0's from there)
            first = press if m["status_rows"] > 0 else frames - 1
            self.token_frames = [evenly_spaced(first + 1, m["max_demo_frames"]), [frames - 1]]
        self.rng = random.Random(seed)

    def gather(self, eps, ts):
        """[N, 3k, S, S] float in [0, 1]: the frame stacks ending at (eps[i], ts[i])."""
        e = torch.tensor(eps, dtype=torch.long)
        t = torch.tensor(ts, dtype=torch.long)
        idx = (t.unsqueeze(1) - (self.k - 1) + torch.arange(self.k).unsqueeze(0)).clamp_min(0)
        raw = self.pixels[e.unsqueeze(1), idx]  # [N, k, S, S, 3]
        n, k, s = raw.size(0), raw.size(1), raw.size(2)
        return raw.permute(0, 1, 4, 2, 3).reshape(n, 3 * k, s, s).to(torch.float).div_(255.0)

    def demos(self, eps):
        segments = []
        for tf in self.token_frames:
            all_e = [e for e in eps for _ in tf]
            all_t = [t for _ in eps for t in tf]
            segments.append((self.gather(all_e, all_t), [len(tf)] * len(eps)))
        return segments

    def pairs(self, num_pairs, group_size):
        """Same-task groups with distinct a's; b another demo of the task; a timestep of b."""
        a, b, task, t = [], [], [], []
        while len(a) < num_pairs:
            n = min(max(group_size, 1), num_pairs - len(a))
            k = self.rng.randrange(self.num_tasks)
            demos = [k * self.demos_per_task + d for d in range(self.demos_per_task)]
            self.rng.shuffle(demos)
            for i in range(n):
                ai = demos[i % len(demos)]
                bi = self.rng.choice([d for d in demos if d != ai])
                a.append(ai)
                b.append(bi)
                task.append(k)
                t.append(self.rng.randrange(self.frames - 1))
        return a, b, task, t

    def targets(self, eps, ts):
        return self.actions[torch.tensor(eps), torch.tensor(ts)]


def concat_segments(parts):
    out = []
    for s in range(len(parts[0])):
        out.append((torch.cat([p[s][0] for p in parts], 0), sum((p[s][1] for p in parts), [])))
    return out


# ---------------------------------------------------------------- FLOP count (hooks)

def count_forward_macs(model, run_forward):
    """Forward MACs of one step: every Conv2d / Linear call from its actual tensors, and the
    attention of every MultiheadAttention call (in/out projections and the two matmuls, which
    do not go through Linear modules)."""
    counts = {"conv": 0, "linear": 0, "attention": 0}

    def conv_hook(mod, inp, out):
        counts["conv"] += out.numel() * (mod.in_channels // mod.groups) * \
            mod.kernel_size[0] * mod.kernel_size[1]

    def linear_hook(mod, inp, out):
        counts["linear"] += out.numel() * mod.in_features

    def mha_hook(mod, inp, out):
        length, batch, d = inp[0].shape
        counts["linear"] += length * batch * (3 * d * d + d * d)
        counts["attention"] += batch * 2 * length * length * d

    handles = []
    for mod in model.modules():
        if isinstance(mod, nn.Conv2d):
            handles.append(mod.register_forward_hook(conv_hook))
        elif isinstance(mod, nn.MultiheadAttention):
            handles.append(mod.register_forward_hook(mha_hook))
        elif isinstance(mod, nn.Linear) and not isinstance(
                mod, nn.modules.linear.NonDynamicallyQuantizableLinear):
            handles.append(mod.register_forward_hook(linear_hook))
    extra = run_forward()  # returns the MACs of the loss matmuls
    for h in handles:
        h.remove()
    counts["attention"] += extra
    return counts


# ---------------------------------------------------------------- main

def keep_freed_heap_memory():
    """The C++ trainer's keepFreedHeapMemory(), via ctypes: glibc keeps freed tensor buffers
    instead of returning them to the kernel and faulting them in again every step."""
    import ctypes
    libc = ctypes.CDLL("libc.so.6")
    M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3
    libc.mallopt(M_MMAP_THRESHOLD, 32 << 20)
    libc.mallopt(M_TRIM_THRESHOLD, 1 << 30)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--config", required=True)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--warmup", type=int, default=10)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--batch", type=int)
    ap.add_argument("--demo-frames", type=int)
    ap.add_argument("--press", type=int)
    ap.add_argument("--demos-per-task", type=int, default=4)
    ap.add_argument("--cxx-params", help="bench_train --dump-params output to compare against")
    ap.add_argument("--default-heap", action="store_true",
                    help="leave glibc's malloc settings alone (the C++ trainer keeps freed "
                         "memory, see keep_freed_heap_memory; by default this script does too)")
    args = ap.parse_args()
    if not args.default_heap:
        keep_freed_heap_memory()

    cfg = load_config(args.config, args.set)
    if cfg["env"] not in ENVS:
        sys.exit(f"train_bench.py: env '{cfg['env']}' unknown (pointmass or pinpad)")
    m, L, O = cfg["model"], cfg["loss"], cfg["optim"]
    if args.batch:
        O["batch_size"] = args.batch
    tasks, default_image, action_dim, discrete, default_frames = ENVS[cfg["env"]]
    size = m["image_size"] or default_image
    frames = args.demo_frames or default_frames
    press = args.press if args.press is not None else frames // 2
    torch.set_num_threads(args.threads)
    torch.manual_seed(cfg["seed"])
    total_steps = args.warmup + args.steps

    out_dim = NUM_CLASSES if discrete else action_dim
    model = OneShotModel(m, size, out_dim, discrete)
    if cfg["precision"] not in ("fp32", "bf16"):
        sys.exit(f"train_bench.py: precision {cfg['precision']}: give fp32 or bf16")
    model.bf16 = cfg["precision"] == "bf16"
    params = list(model.parameters())
    opt = torch.optim.Adam(params, lr=O["lr"], weight_decay=O["weight_decay"])
    data = Batches(cfg, size, frames, press, args.demos_per_task, cfg["seed"] + 12345)
    batch = O["batch_size"]
    ssl_on = L["self_supervised_weight"] > 0
    n_eps = tasks * args.demos_per_task
    ssl_n = min(O["ssl_batch_size"], n_eps) if ssl_on else 0
    contrastive = L["contrastive_weight"] > 0
    max_norm = O["grad_clip_norm"] if O["grad_clip_norm"] > 0 else float("inf")

    def lr_at(s):
        if s < O["warmup_steps"]:
            return O["lr"] * (s + 1) / O["warmup_steps"]
        if not O["cosine_decay"]:
            return O["lr"]
        span = max(1, total_steps - O["warmup_steps"])
        p = min(1.0, (s - O["warmup_steps"]) / span)
        r = O["min_lr_ratio"]
        return O["lr"] * (r + (1.0 - r) * 0.5 * (1.0 + math.cos(math.pi * p)))

    def forward(step):
        """Losses of one step; returns (total, loss matmul MACs)."""
        a, b, task, t = data.pairs(batch, O["pairs_per_task"])
        parts = [data.demos(a)]
        if ssl_on:  # two views of ssl_n demos (no crop / flip augmentation here)
            pool = list(range(n_eps))
            data.rng.shuffle(pool)
            parts += [data.demos(pool[:ssl_n]), data.demos(pool[:ssl_n])]
        z = model.embed(concat_segments(parts))
        total = torch.zeros(())
        # one imitation timestep per pair (samples_per_pair copies)
        spp = O["samples_per_pair"]
        eps = [e for e in b for _ in range(spp)]
        ts = [x for x in t for _ in range(spp)]
        zi = torch.tensor([i for i in range(batch) for _ in range(spp)], dtype=torch.long)
        states = data.gather(eps, ts)
        target = data.targets(eps, ts)
        out = model.act(states, z.index_select(0, zi))
        l_im = imitation_loss(out, target, discrete)
        total = total + l_im
        l_im.item()
        extra = 0
        if contrastive:
            l_c = info_nce(z[:batch], torch.tensor(task, dtype=torch.long), L["temperature"])
            total = total + L["contrastive_weight"] * l_c
            l_c.item()
            extra += batch * batch * m["embedding_dim"]
        if ssl_on:
            p = model.project(z[batch:batch + 2 * ssl_n])
            l_s = self_supervised_info_nce(p[:ssl_n], p[ssl_n:], L["temperature"])
            total = total + L["self_supervised_weight"] * l_s
            l_s.item()
            extra += 4 * ssl_n * ssl_n * m["embedding_dim"]
        return total, extra

    def train_step(step):
        model.train()
        for group in opt.param_groups:
            group["lr"] = lr_at(step)
        total, _ = forward(step)
        opt.zero_grad()
        total.backward()
        gn = float(torch.nn.utils.clip_grad_norm_(params, max_norm))
        loss = total.item()
        if math.isfinite(loss) and math.isfinite(gn):
            opt.step()
        else:
            opt.zero_grad()
        return loss

    with torch.no_grad():
        macs = count_forward_macs(model, lambda: forward(0)[1])
    flops_fwd = 2.0 * sum(macs.values())
    flops_step = 3.0 * flops_fwd

    num_params = sum(p.numel() for p in params)
    per_module = {}
    for name, p in model.named_parameters():
        top = name.split(".")[0]
        per_module[top] = per_module.get(top, 0) + p.numel()

    match = ""
    if args.cxx_params:
        cxx = {}
        with open(args.cxx_params) as f:
            for line in f:
                parts = line.split()
                if parts:
                    cxx[parts[0]] = [int(x) for x in parts[1:]]
        py = {n: list(p.shape) for n, p in model.named_parameters()}
        missing = sorted(set(cxx) - set(py))
        extra = sorted(set(py) - set(cxx))
        shape = sorted(n for n in set(cxx) & set(py) if cxx[n] != py[n])
        ok = not (missing or extra or shape)
        match = "1" if ok else "0"
        for n in missing:
            print(f"param mismatch: only in C++: {n} {cxx[n]}", file=sys.stderr)
        for n in extra:
            print(f"param mismatch: only in PyTorch: {n} {py[n]}", file=sys.stderr)
        for n in shape:
            print(f"param mismatch: {n} C++ {cxx[n]} PyTorch {py[n]}", file=sys.stderr)

    step = 0
    for _ in range(args.warmup):
        train_step(step)
        step += 1
    times = []
    last = 0.0
    t0 = time.perf_counter()
    for _ in range(args.steps):
        s0 = time.perf_counter()
        last = train_step(step)
        times.append(time.perf_counter() - s0)
        step += 1
    seconds = time.perf_counter() - t0
    it_per_s = args.steps / seconds
    times.sort()

    tokens = [len(tf) for tf in data.token_frames]
    embed_images = sum((batch + 2 * ssl_n) * t for t in tokens)
    kv = [("impl", "pytorch"), ("torch_version", torch.__version__), ("env", cfg["env"]),
          ("config", args.config), ("torch_threads", torch.get_num_threads()),
          ("precision", cfg["precision"]),
          ("heap", "default" if args.default_heap else "kept"),
          ("batch", batch), ("image_size", size), ("frame_stack", m["frame_stack"]),
          ("demo_encoder", m["demo_encoder"]), ("conv_film", int(bool(m["conv_film"]))),
          ("demo_frames", frames), ("press", press), ("demos_per_task", args.demos_per_task),
          ("demo_tokens", ",".join(map(str, tokens))), ("embed_images", embed_images),
          ("policy_images", batch * O["samples_per_pair"]), ("ssl_demos", ssl_n),
          ("params", num_params)]
    kv += [(f"params_{k}", v) for k, v in sorted(per_module.items())]
    if match:
        kv.append(("params_match_cxx", match))
    kv += [("macs_fwd_conv", macs["conv"]), ("macs_fwd_linear", macs["linear"]),
           ("macs_fwd_attention", macs["attention"]), ("flops_fwd", flops_fwd),
           ("flops_step", flops_step), ("warmup", args.warmup), ("steps", args.steps),
           ("seconds", f"{seconds:.6g}"), ("median_step_ms", f"{1e3 * times[len(times) // 2]:.6g}"),
           ("min_step_ms", f"{1e3 * times[0]:.6g}"),
           ("it_per_s", f"{it_per_s:.6g}"), ("samples_per_s", f"{it_per_s * batch:.6g}"),
           ("gflops", f"{flops_step * it_per_s / 1e9:.6g}"), ("last_loss", f"{last:.6g}")]
    for k, v in kv:
        print(f"{k}={v}")


if __name__ == "__main__":
    main()
