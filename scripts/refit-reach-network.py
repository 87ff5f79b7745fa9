#!/usr/bin/python3
"""Refits a trained reach network to its own replay store, for diagnosis.

Reads MODELS/model.causact (format 6 or 7), fits a fresh reach network with --hidden sigmoid
hidden units to the items of the reach trainer's replay store (inputs: the scaled percept;
targets: the scaled goal; each item weighted by its score) from --starts random starts
(weights uniform in [-0.5, 0.5], the learner's init_range), by full-batch L-BFGS on the mean of
score × ½‖y − t‖², keeps the fit of least loss, and writes a copy of MODELS to OUT whose reach
network is that fit (format 6: no checksum, which the loader accepts). It prints the store's
size, the trained network's loss and the refit's. `causact evaluate --models OUT --stages
reach` then shows what the same store gives with another fit or another width: a store that
holds a region but a network that misses it is a fitting problem, not a data problem.

Usage: refit-reach-network.py MODELS OUT [--hidden H] [--starts K] [--seed S]
"""
import argparse
import os
import shutil

import numpy as np
from scipy.optimize import minimize


def read_reach(path):
    """The reach network ({'shape', 'w1', 'b1', 'w2', 'b2'}; w1, w2 row-major) and its store's
    items as arrays (inputs, targets, scores)."""
    net, items, inside = {}, [], False
    for line in open(path).read().split('\n'):
        f = line.split()
        if not f:
            continue
        if f[0] == 'reach-network':
            inside = True
        if f[0] == 'end-reach-trainer':
            break
        if not inside:
            continue
        if f[0] == 'mlp':
            net['shape'] = tuple(map(int, f[1:4]))
            if f[4] != 'sigmoid':
                raise SystemExit(f'{path}: the reach network is not sigmoid ({f[4]})')
        elif f[0] in ('w1', 'b1', 'w2', 'b2'):
            net[f[0]] = np.array(list(map(float, f[1:])))
        elif f[0] == 'item':
            n = int(f[1])
            m = int(f[2 + n])
            items.append((list(map(float, f[2:2 + n])), list(map(float, f[3 + n:3 + n + m])),
                          float(f[3 + n + m])))
    if 'shape' not in net or not items:
        raise SystemExit(f'{path}: no reach network with a replay store')
    x = np.array([a for a, _, _ in items])
    t = np.array([b for _, b, _ in items])
    s = np.array([c for _, _, c in items])
    return net, x, t, s


def sigmoid(z):
    return 1 / (1 + np.exp(-z))


def unpack(p, shape):
    i, h, o = shape
    k = 0
    w1 = p[k:k + h * i].reshape(h, i); k += h * i
    b1 = p[k:k + h]; k += h
    w2 = p[k:k + o * h].reshape(o, h); k += o * h
    return w1, b1, w2, p[k:k + o]


def loss(p, shape, x, t, s):
    w1, b1, w2, b2 = unpack(p, shape)
    y = sigmoid(sigmoid(x @ w1.T + b1) @ w2.T + b2)
    return float(np.sum(s[:, None] * 0.5 * (y - t) ** 2) / len(x))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('models')
    ap.add_argument('out')
    ap.add_argument('--hidden', type=int, default=3)
    ap.add_argument('--starts', type=int, default=10)
    ap.add_argument('--seed', type=int, default=1)
    a = ap.parse_args()
    if os.path.exists(a.out):
        raise SystemExit(f'{a.out}: exists')
    path = os.path.join(a.models, 'model.causact')
    net, x, t, s = read_reach(path)
    i, _, o = net['shape']
    trained = loss(np.concatenate([net['w1'], net['b1'], net['w2'], net['b2']]), net['shape'], x, t, s)
    shape = (i, a.hidden, o)
    n = a.hidden * i + a.hidden + o * a.hidden + o
    rng = np.random.default_rng(a.seed)
    best = None
    for _ in range(a.starts):
        r = minimize(loss, rng.uniform(-0.5, 0.5, n), args=(shape, x, t, s), method='L-BFGS-B',
                     options={'maxiter': 5000})
        if best is None or r.fun < best.fun:
            best = r
    w1, b1, w2, b2 = unpack(best.x, shape)
    numbers = lambda v: ' '.join(repr(float(z)) for z in v)
    lines, inside, done = [], False, False
    for line in open(path).read().split('\n'):
        key = line.split()[0] if line.split() else ''
        if key == 'reach-network':
            inside = True
        if key == 'causact-model':
            line = 'causact-model 6'
        elif key == 'checksum':
            continue
        elif inside and not done:
            if key == 'mlp':
                line = f'   mlp {i} {a.hidden} {o} sigmoid'
            elif key == 'w1':
                line = '    w1 ' + numbers(w1.flatten())
            elif key == 'b1':
                line = '    b1 ' + numbers(b1)
            elif key == 'w2':
                line = '    w2 ' + numbers(w2.flatten())
            elif key == 'b2':
                line, done = '    b2 ' + numbers(b2), True
        lines.append(line)
    shutil.copytree(a.models, a.out)
    with open(os.path.join(a.out, 'model.causact'), 'w') as f:
        f.write('\n'.join(lines))
    print(f'store {len(x)} items; trained (hidden {net["shape"][1]}) loss {trained:.5f}; '
          f'refit (hidden {a.hidden}, best of {a.starts}) loss {best.fun:.5f}')


if __name__ == '__main__':
    main()
