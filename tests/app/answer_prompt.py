"""Runs a command on a pseudo-terminal, as a person at a terminal would, and answers its
first prompt that ends in "[y/N] " with the given answer.

usage: answer_prompt.py ANSWER COMMAND [ARG...]
Prints everything the command wrote, then "[answered]" when it answered a prompt; exits
with the command's exit code (killed after 120 s: 99).
"""
import os
import pty
import select
import sys
import time

answer = sys.argv[1].encode() + b"\n"
pid, fd = pty.fork()
if pid == 0:
    os.execv(sys.argv[2], sys.argv[2:])

output = b""
answered = False
deadline = time.monotonic() + 120.0
while time.monotonic() < deadline:
    ready, _, _ = select.select([fd], [], [], 0.5)
    if not ready:
        continue
    try:
        chunk = os.read(fd, 4096)
    except OSError:  # the command closed the terminal: it has ended
        break
    if not chunk:
        break
    output += chunk
    if not answered and output.rstrip().endswith(b"[y/N]"):
        os.write(fd, answer)
        answered = True
if time.monotonic() >= deadline:
    os.kill(pid, 9)
sys.stdout.write(output.decode(errors="replace"))
if answered:
    sys.stdout.write("\n[answered]\n")
_, status = os.waitpid(pid, 0)
code = os.waitstatus_to_exitcode(status)
sys.exit(99 if code < 0 else code)
