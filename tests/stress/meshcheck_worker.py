#!/usr/bin/env python3
"""Runs meshcheck.py for one request a line, in one process: numpy, meshio and shapely are
imported once, not once a mesh (0.66 s of a stress case's 3.3 s here).

A request is a JSON list of meshcheck.py's arguments; the answer a JSON line
{"status": exit status, "stdout": ..., "stderr": ...}. run_stress.py keeps one worker per job
(MeshcheckWorker below) and starts a new one when a check does not answer in time.
"""
import contextlib
import io
import json
import os
import select
import subprocess
import sys


def serve(meshcheck_path):
    sys.path.insert(0, os.path.dirname(os.path.abspath(meshcheck_path)))
    import meshcheck  # the shared checker, unchanged: its main(argv) is what the command line runs
    for line in sys.stdin:
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                status = meshcheck.main(json.loads(line))
            except SystemExit as e:  # argparse's errors
                status = e.code if isinstance(e.code, int) else 2
            except Exception as e:  # a checker that cannot judge: the caller reports it
                print(f"meshcheck raised {e!r}", file=sys.stderr)
                status = 3
        sys.__stdout__.write(json.dumps({"status": status, "stdout": out.getvalue(), "stderr": err.getvalue()}) + "\n")
        sys.__stdout__.flush()


class MeshcheckWorker:
    """A meshcheck_worker.py process: run(argv, timeout) answers as subprocess.run would."""

    def __init__(self, meshcheck_path):
        self.meshcheck_path = meshcheck_path
        self.proc = None

    def run(self, argv, timeout):
        if self.proc is None or self.proc.poll() is not None:
            self.proc = subprocess.Popen(["/usr/bin/python3", os.path.abspath(__file__), self.meshcheck_path],
                                         stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        self.proc.stdin.write(json.dumps(argv) + "\n")
        self.proc.stdin.flush()
        ready, _, _ = select.select([self.proc.stdout], [], [], timeout)
        answer = self.proc.stdout.readline() if ready else ""
        if not answer:  # timed out, or the worker died: the next run starts a new one
            self.close()
            raise subprocess.TimeoutExpired(["meshcheck.py", *argv], timeout)
        return json.loads(answer)

    def close(self):
        if self.proc is not None:
            self.proc.kill()
            self.proc.wait()
            self.proc = None


if __name__ == "__main__":
    serve(sys.argv[1])
