"""check_bad_checkpoint.py PACKAGE_DIR SCRATCH GOOD.chk: the reader refuses, with the file's name
and a reason, a file that is not a checkpoint and a checkpoint cut off inside its header."""
import os
import sys

sys.path.insert(0, sys.argv[1])
import shizuku  # noqa: E402

scratch, good = sys.argv[2], sys.argv[3]
os.makedirs(scratch, exist_ok=True)
with open(good, "rb") as f:
    data = f.read()
cases = {"not_a_checkpoint.chk": (b"SOMETHING ELSE" + data[14:], "not a Shizuku checkpoint"),
         "cut_off.chk": (data[:40], "truncated checkpoint header")}
for name, (content, reason) in cases.items():
    path = os.path.join(scratch, name)
    with open(path, "wb") as f:
        f.write(content)
    try:
        shizuku.readCheckpoint(path)
    except ValueError as e:
        if path not in str(e) or reason not in str(e):
            sys.exit(f"FAILED: {name}: message '{e}' lacks the path or '{reason}'")
    else:
        sys.exit(f"FAILED: {name} was read as a checkpoint")
print("check_bad_checkpoint.py: bad checkpoints refused")
