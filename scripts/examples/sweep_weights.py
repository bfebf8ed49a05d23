#!/usr/bin/env python3
"""How the matching weights change the match and the motion: eta (bone angles) against gamma (bone
lengths), for teaching what each cue contributes. The paper's matcher picks its pairs by them (the default
matcher's body plan picks the pairs by role, and the weights only score them).

    PYTHONPATH=build/python python3 scripts/examples/sweep_weights.py SEQUENCE IMAGE [STEPS]

Prints, per eta (gamma = 1 - eta), the node pairs, their mean confidence, and how far the target's
vertices move from those of the middle setting over the whole motion (pixels, mean over frames).
"""
import sys

import numpy as np

import retarget2d


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        steps = int(argv[3]) if len(argv) > 3 else 5
        if steps < 2:
            raise ValueError
    except ValueError:
        print(f"sweep_weights: STEPS {argv[3]}: must be a whole number, 2 or more", file=sys.stderr)
        return 2
    try:
        rt = retarget2d.Retargeter(retarget2d.read_sequence(argv[1]), retarget2d.read_target(argv[2]), matcher="paper")
    except retarget2d.InputError as e:
        print(f"sweep_weights: {e}", file=sys.stderr)
        return 2
    middle = [rt.frame(t).vertices for t in range(len(rt))]  # eta = gamma = 0.5, the default (not always a step)
    print("  eta  gamma  pairs  confidence  moved_px")
    for eta in np.linspace(0, 1, steps):
        try:
            rt.set_weights(eta, 1 - eta)
        except retarget2d.InputError as e:  # too few pairs: the previous match is kept
            print(f"{eta:5.2f}  {1 - eta:5.2f}  {e}", flush=True)
            continue
        moved = np.mean([np.linalg.norm(rt.frame(t).vertices - middle[t], axis=1).mean() for t in range(len(rt))])
        print(f"{eta:5.2f}  {1 - eta:5.2f}  {len(rt.pairs):5d}  {rt.confidence:10.3f}  {moved:8.2f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
