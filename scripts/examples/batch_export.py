#!/usr/bin/env python3
"""One reference motion onto several target drawings, every frame exported, as `retarget2d run` would.

    PYTHONPATH=build/python python3 scripts/examples/batch_export.py SEQUENCE OUTDIR IMAGE [IMAGE ...]

Each target goes to OUTDIR/<its folder or file name>/ (report.json, mesh/, frames/, animation.mp4).
"""
import os
import sys

import retarget2d


def main(argv):
    if len(argv) < 4:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    reference, outdir, images = argv[1], argv[2], argv[3:]
    try:
        sequence = retarget2d.read_sequence(reference)
        os.makedirs(outdir, exist_ok=True)
        for image in images:
            # data/characters/camel/image.png -> camel; goat.png -> goat
            stem = os.path.splitext(os.path.basename(image))[0]
            name = os.path.basename(os.path.dirname(os.path.abspath(image))) if stem == "image" else stem
            rt = retarget2d.Retargeter(sequence, retarget2d.read_target(image))
            report = rt.write(os.path.join(outdir, name), formats="obj,png,mp4")
            print(f"{name}: {report['frames']} frames, {report['flipped']} turned triangles, "
                  f"{report['solve_ms']:.2f} ms a frame, {len(rt.pairs)} node pairs", flush=True)
    except retarget2d.InputError as e:
        print(f"batch_export: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
