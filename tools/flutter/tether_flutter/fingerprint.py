"""What a run's result depends on, as one hash: the cache key of the flutter search.

A runner may say it itself (--fingerprint: a command that prints a hash of the inputs it would
write and the programs it would run; agard_case.py --fingerprint does). Otherwise the hash
covers the runner's command line with the speed index and record length filled in, and the
contents of every file the command names — so a changed option, input file or program always
makes a new run, though a file that such a file names (a mesh named in an input) is not seen.
"""
import hashlib
import os
import shlex
import subprocess


def file_digest(path, digest):
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)


def of_command(command):
    """The hash of a command line and of the files it names."""
    digest = hashlib.sha256(command.encode())
    for token in shlex.split(command):
        for candidate in (token, token.split("=", 1)[-1]):
            if os.path.isfile(candidate):
                digest.update(candidate.encode())
                file_digest(candidate, digest)
    return digest.hexdigest()


def of_runner(fingerprint_template, runner_template, values):
    """The run's fingerprint: the runner's own (printed by fingerprint_template) or of_command."""
    if fingerprint_template:
        command = fingerprint_template.format(**values)
        out = subprocess.run(shlex.split(command), capture_output=True, text=True, timeout=600)
        text = out.stdout.strip().split()
        if out.returncode != 0 or not text:
            raise RuntimeError(f"the fingerprint command failed (exit {out.returncode}): {command}\n"
                               f"{out.stderr[-2000:]}")
        return hashlib.sha256(text[-1].encode()).hexdigest()
    return of_command(runner_template.format(**values))
