#!/usr/bin/python3
"""Write a large eigenhand-pool/1 file for load benchmarks: the grasps of a
shipped pool repeated, each copy with a new id (`ID-rN`), until the file
reaches a given size. Written line by line (constant memory), deterministic.

    /usr/bin/python3 tools/pools/make_large_pool.py pools/household-2f.yaml 50 /tmp/pool-50mb.yaml

The input must be in the writer's layout (`eigenhand pool build-planar`,
tools/pools/make_gripper2f_basics.py): `grasps:` at the top level, each grasp
starting with a line `  - id: NAME`. Comment lines inside the grasps are kept.
"""
import sys


def split_pool(lines):
    """The header (up to and including `grasps:`) and the grasps, each a list of lines."""
    start = next(i for i, line in enumerate(lines) if line.rstrip("\n") == "grasps:")
    header, grasps, current = lines[: start + 1], [], None
    for line in lines[start + 1:]:
        if line.startswith("  - id: "):
            current = [line]
            grasps.append(current)
        elif current is not None:
            current.append(line)
    if not grasps:
        sys.exit("no grasps found (expected lines starting with '  - id: ')")
    return header, grasps


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    source, megabytes, output = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    with open(source) as f:
        header, grasps = split_pool(f.readlines())
    target = int(megabytes * 1e6)
    written, copies = 0, 0
    with open(output, "w") as out:
        for line in header:
            out.write(line)
            written += len(line)
        while written < target:
            for grasp in grasps:
                name = grasp[0][len("  - id: "):].rstrip("\n")
                first = "  - id: %s-r%d\n" % (name, copies)
                out.write(first)
                written += len(first)
                for line in grasp[1:]:
                    out.write(line)
                    written += len(line)
            copies += 1
    print("%s: %d grasps, %d bytes" % (output, copies * len(grasps), written))


if __name__ == "__main__":
    main()
