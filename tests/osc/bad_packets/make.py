# Writes the corpus of bad packets (run once; the files are committed): each <name>.osc is one UDP
# packet, and reasons.txt says the reason the server must give for it (docs/osc.md, Replies).
#   python3 tests/osc/bad_packets/make.py
import os, struct

here = os.path.dirname(os.path.abspath(__file__))

def s(x):
    b = x.encode() + b"\0"
    return b + b"\0" * (-len(b) % 4)

def msg(addr, tags, *args):
    return s(addr) + s("," + tags) + b"".join(args)

def bundle(t, *elems):
    return b"#bundle\0" + struct.pack(">Q", t) + b"".join(struct.pack(">I", len(e)) + e for e in elems)

f = lambda x: struct.pack(">f", x)
i = lambda x: struct.pack(">i", x)
good = msg("/voice/tone/frequency", "f", f(440))
deep = good
for _ in range(9):
    deep = bundle(1, deep)

cases = {
    "not_a_multiple_of_4": (b"/abc\0\0", "malformed"),
    "neither_message_nor_bundle": (b"xyz\0", "malformed"),
    "no_type_tags": (s("/status"), "type_tags"),
    "unknown_type_tag": (msg("/status", "Q"), "type_tags"),
    "string_not_terminated": (s("/get") + s(",s") + b"abcd", "malformed"),
    "argument_cut_off": (s("/voice/tone/frequency") + s(",f"), "malformed"),
    "bundle_too_short": (b"#bundle\0\0\0\0\0", "truncated"),
    "bundle_element_too_long": (b"#bundle\0" + struct.pack(">Q", 1) + struct.pack(">I", 64) + good, "truncated"),
    "bundle_nested_too_deep": (deep, "too_deep"),
    "string_too_long": (msg("/get", "s", s("/" + "a" * 2000)), "too_large"),
    "blob_too_large": (msg("/get", "b", struct.pack(">I", 20000) + b"\0" * 20000), "too_large"),
    "unknown_address": (msg("/voice/tone/frequncy", "f", f(440)), "unknown_address"),
    "pattern_matches_nothing": (msg("/nowhere/*", "f", f(1)), "unknown_address"),
    "wrong_types": (msg("/voice/tone/frequency", "s", s("high")), "wrong_types"),
    "too_many_arguments": (msg("/voice/tone/frequency", "ff", f(440), f(1)), "wrong_types"),
    "read_only": (msg("/mapping/0/from", "s", s("x")), "wrong_types"),
    "out_of_range": (msg("/voice/tone/frequency", "f", f(30000)), "out_of_range"),
    "not_finite_nan": (msg("/voice/tone/frequency", "f", struct.pack(">I", 0x7FC00000)), "not_finite"),
    "not_finite_inf": (msg("/scene/ball/position", "fff", f(0), struct.pack(">I", 0x7F800000), f(0)), "not_finite"),
    "transport": (msg("/transport/play", ""), "refused"),
}
with open(os.path.join(here, "reasons.txt"), "w") as out:
    out.write("# <file> <reason>: the /fail each packet of this folder must give (tests/osc/corpus_test.cpp)\n")
    for name, (data, reason) in sorted(cases.items()):
        with open(os.path.join(here, name + ".osc"), "wb") as fh:
            fh.write(data)
        out.write(f"{name}.osc {reason}\n")
