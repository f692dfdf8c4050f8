#!/usr/bin/env python3
"""Checks autodrive's CAN codec against cantools (an independent DBC codec).

Usage: cantools_crosscheck.py DBC DIR   (DIR from `autodrive can vectors --out DIR`)
For every frame the C++ side encoded: cantools decodes its bytes to the values
the C++ side decoded, and cantools encodes those values to the same bytes; and
cantools' candump log reader reads DIR/can.log to the same frames.
"""
import json
import sys

import cantools
from cantools.logreader import Parser


def main():
    db = cantools.database.load_file(sys.argv[1])
    frames = []
    bad = 0
    with open(sys.argv[2] + "/vectors.jsonl") as f:
        for line in f:
            v = json.loads(line)
            msg = db.get_message_by_frame_id(v["id"])
            data = bytes.fromhex(v["hex"])
            frames.append((v["id"], data))
            decoded = msg.decode(data, decode_choices=False, scaling=True)
            for name, value in v["values"].items():
                sig = msg.get_signal_by_name(name)
                if abs(decoded[name] - value) > 1e-9 + 1e-9 * abs(value):
                    bad += 1
                    print(f"{v['message']}.{name}: cantools {decoded[name]} vs autodrive {value}")
            again = msg.encode(v["values"], scaling=True, strict=True)
            if again != data:
                bad += 1
                print(f"{v['message']}: cantools encodes {again.hex()} vs autodrive {data.hex()}")
    with open(sys.argv[2] + "/can.log") as f:
        logged = [(entry.frame_id, entry.data) for entry in Parser(f)]
    if logged != frames:
        bad += 1
        print(f"can.log: cantools read {len(logged)} frames, they differ from the {len(frames)} written")
    # Every message of the DBC must have been compared, or agreement means little.
    seen = {fid for fid, _ in frames}
    unseen = [m.name for m in db.messages if m.frame_id not in seen]
    if unseen:
        bad += 1
        print(f"no vectors for {', '.join(unseen)} ({len(frames)} frames in all)")
    if bad:
        sys.exit(f"{bad} disagreements")
    print(f"cantools agrees on {len(frames)} frames of {len(db.messages)} messages and on can.log")


if __name__ == "__main__":
    main()
