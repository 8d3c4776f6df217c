#!/usr/bin/env python3
"""Imitation probe: can the one-shot model learn to act on a pointmass dataset at all?

Trains bench/train_bench.py's model (the C++ model, parameter for parameter) with the
imitation loss only, the task given as a fixed random unit z per task (an oracle
embedding), on the frames of a demo directory, and prints every 250 steps the squared
action error on held-out episodes: all steps, the first 8 steps (where the expert moves)
and the rest. Predicting zero gives the 'early' error of the expert's own actions.

  /usr/bin/python3 bench/imitation_probe.py --dataset /tmp/ssosil_collection_bench \
      [--episodes 1200] [--steps 1000] [--input-scale 4] [--film-zero-init] \
      [--spatial-softmax] [--no-conv-film] [--seed 0]

Frames are downscaled to 32x32 (2x2 means, as INTER_AREA does for a 64x64 frame) and
stacked with the previous frame, as config/pointmass.yaml does. One torch thread.
"""

import argparse
import glob
import math
import os
import sys
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import train_bench as tb  # noqa: E402
import train_bench_model as tbm  # noqa: E402

EARLY_STEPS = 8


def load(dataset, episodes, seed):
    import rosbag
    files = sorted(glob.glob(os.path.join(dataset, "*.bag")))
    if not files:
        sys.exit("imitation_probe.py: no bags in %s" % dataset)
    np.random.RandomState(seed).shuffle(files)
    states, actions, tasks, episode, step = [], [], [], [], []
    for e, path in enumerate(files[:episodes]):
        frames, acts = [], []
        task = None
        for topic, m, _ in rosbag.Bag(path).read_messages(topics=["/image", "/action",
                                                                 "/episode_info"]):
            if topic == "/image":
                a = np.frombuffer(m.data, np.uint8).reshape(m.height, m.width, 3)
                if m.height % 32 or m.width % 32:
                    sys.exit("imitation_probe.py: %s: %dx%d frames" % (path, m.width, m.height))
                f = m.height // 32
                frames.append(a.reshape(32, f, 32, f, 3).mean((1, 3)).astype(np.uint8))
            elif topic == "/action":
                acts.append(list(m.continuous))
            elif task is None:
                task = m.task_id
        for t in range(len(acts)):
            prev = frames[max(t - 1, 0)]
            states.append(np.concatenate([prev, frames[t]], 2).transpose(2, 0, 1))
            actions.append(acts[t])
            tasks.append(task)
            episode.append(e)
            step.append(t)
    return (torch.tensor(np.stack(states)), torch.tensor(np.array(actions, np.float32)),
            torch.tensor(tasks), np.array(episode), torch.tensor(step))


def add_spatial_softmax(model, strides):
    """Expected x/y of every last-layer channel's softmax, beside the flattened features."""
    fe = model.frame_encoder
    side = 32
    for s in strides:
        side = (side + 2 - 3) // s + 1
    channels = fe.fc.in_features // (side * side)
    fe.fc = nn.Linear(fe.fc.in_features + 2 * channels, fe.fc.out_features)
    tbm.he_init(fe.fc)
    ramp = torch.linspace(-1, 1, side)

    def forward(x, z=None):
        h = (x - 0.5) * fe.input_scale
        for i in range(fe.num_layers):
            h = getattr(fe, "conv%d" % i)(h)
            if z is not None and fe.has_film and i >= fe.first_film:
                g, b = getattr(fe, "film%d" % i)(z).chunk(2, 1)
                h = h * (1 + g[..., None, None]) + b[..., None, None]
            h = torch.relu(h)
        p = torch.softmax(h.flatten(2), 2).view_as(h)
        kx = (p.sum(2) * ramp).sum(2)
        ky = (p.sum(3) * ramp).sum(2)
        return torch.relu(fe.fc(torch.cat([h.flatten(1), kx, ky], 1)))

    fe.forward = forward


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dataset", required=True)
    ap.add_argument("--episodes", type=int, default=1200)
    ap.add_argument("--held-out-episodes", type=int, default=60)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--lr", type=float, default=1e-3)
    ap.add_argument("--input-scale", type=float, default=1.0)
    ap.add_argument("--film-zero-init", action="store_true")
    ap.add_argument("--spatial-softmax", action="store_true")
    ap.add_argument("--no-conv-film", action="store_true")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(args.seed)

    t0 = time.time()
    S, A, T, E, ST = load(args.dataset, args.episodes, args.seed)
    train = torch.tensor(E < E.max() + 1 - args.held_out_episodes)
    train_idx = train.nonzero().view(-1)
    test_idx = (~train).nonzero().view(-1)
    print("%d frames of %d episodes loaded in %.1f s; %d held-out frames" % (
        len(S), E.max() + 1, time.time() - t0, len(test_idx)), flush=True)

    strides = [2, 1, 2, 1, 1]
    m = dict(tb.MODEL_DEFAULTS)
    m.update(frame_stack=2, image_size=32, conv_channels=[32, 64, 64, 128, 128],
             conv_strides=strides, feature_dim=128, embedding_dim=64, hidden=128,
             film_blocks=3, conv_film=not args.no_conv_film,
             input_scale=args.input_scale, film_zero_init=args.film_zero_init,
             demo_encoder="final_frame")
    model = tbm.OneShotModel(m, 32, 2, False)
    if args.spatial_softmax:
        add_spatial_softmax(model, strides)
    g = torch.Generator().manual_seed(args.seed + 1)
    task_z = F.normalize(torch.randn(int(T.max()) + 1, 64, generator=g), dim=1)
    opt = torch.optim.Adam(model.parameters(), args.lr)

    def evaluate():
        with torch.no_grad():
            out = model.act(S[test_idx].float() / 255, task_z[T[test_idx]])
            err = ((out - A[test_idx]) ** 2).mean(1)
            early = ST[test_idx] < EARLY_STEPS
            return float(err.mean()), float(err[early].mean()), float(err[~early].mean())

    print("settings:", vars(args), flush=True)
    t0 = time.time()
    for step in range(args.steps + 1):
        if step % 250 == 0 or step == args.steps:
            err_all, err_early, err_rest = evaluate()
            print("step %5d  held-out error all %.4f  first %d steps %.4f  rest %.4f  (%.0f s)" % (
                step, err_all, EARLY_STEPS, err_early, err_rest, time.time() - t0), flush=True)
        if step == args.steps:
            break
        idx = train_idx[torch.randint(0, len(train_idx), (64,), generator=g)]
        lr = args.lr * 0.5 * (1 + math.cos(math.pi * step / args.steps)) * min(1, (step + 1) / 200)
        for group in opt.param_groups:
            group["lr"] = lr
        loss = tbm.imitation_loss(model.act(S[idx].float() / 255, task_z[T[idx]]), A[idx], False)
        opt.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        opt.step()


if __name__ == "__main__":
    main()
