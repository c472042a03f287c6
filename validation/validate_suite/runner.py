"""Runs graindamp and the Ritz reference, several at once, with a progress line on stderr."""
import concurrent.futures
import os
import subprocess
import sys
import time


class Runner:
    """graindamp and the Ritz reference (their paths), the output folder, the number of
    runs at once and the threads of each; the progress line says which case runs and how
    long is left."""

    def __init__(self, graindamp, ritz, output, jobs, threads=1):
        self.graindamp, self.ritz, self.output, self.jobs = graindamp, ritz, output, jobs
        self.threads = threads
        self.progress = ""
        self.case_index = self.case_count = 0
        self.started = time.monotonic()
        self.predicted_total_s = 0.0

    def say(self, text):
        elapsed = time.monotonic() - self.started
        line = (f"[{self.case_index}/{self.case_count}] {text}; {elapsed:5.0f} s elapsed, "
                f"about {max(self.predicted_total_s - elapsed, 0):.0f} s left")
        if sys.stderr.isatty():
            sys.stderr.write("\r" + line[:150].ljust(150))
        else:
            sys.stderr.write(line + "\n")
        sys.stderr.flush()

    def graindamp_command(self, args, folder, allowed=(0,)):
        """graindamp ARGS --output FOLDER; its output in FOLDER/log.txt. Returns the status."""
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "log.txt"), "w") as log:
            status = subprocess.run([self.graindamp] + args + ["--output", folder,
                                                               "--threads", str(self.threads)],
                                    stdout=log, stderr=subprocess.STDOUT).returncode
        if status not in allowed:
            with open(os.path.join(folder, "log.txt")) as log:
                tail = log.read()[-1500:]
            raise RuntimeError(f"graindamp {' '.join(args[:2])} exited with {status} "
                               f"(in {folder}):\n{tail}")
        return status

    def job(self, args, folder):
        """A job for parallel(): graindamp ARGS into FOLDER, returning FOLDER."""
        return lambda: (self.graindamp_command(args, folder), folder)[1]

    def parallel(self, jobs):
        """Runs the callables in jobs (label -> callable) on self.jobs workers."""
        results, done = {}, 0
        with concurrent.futures.ThreadPoolExecutor(self.jobs) as pool:
            futures = {pool.submit(f): label for label, f in jobs.items()}
            for future in concurrent.futures.as_completed(futures):
                done += 1
                results[futures[future]] = future.result()
                self.say(f"{self.progress}: {done} of {len(jobs)} runs done")
        return results
