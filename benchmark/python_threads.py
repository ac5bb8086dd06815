#!/usr/bin/python3
"""Two maps in two Python threads against the same two maps one after the other.

The module releases the GIL while it computes, so on a machine with two idle cores the
two threads should take about half the serial time (ratio near 0.5; 1 would mean the
GIL serializes them). Each map uses one solver thread, so the cores are the threads'.

usage: PYTHONPATH=build/python /usr/bin/python3 benchmark/python_threads.py [FACES] [GENERATOR]
(FACES per tube, default 40000; GENERATOR default build/bin/generate_tube)
"""
import os
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np

import cylindrical_parameterization as cp


def read_off(path):
    words = open(path).read().split()
    n, m = int(words[1]), int(words[2])
    vertices = np.array(words[4:4 + 3 * n], dtype=np.float64).reshape(n, 3)
    faces = np.array(words[4 + 3 * n:4 + 3 * n + 4 * m], dtype=np.int64).reshape(m, 4)[:, 1:]
    return vertices, np.ascontiguousarray(faces)


def main():
    faces = int(sys.argv[1]) if len(sys.argv) > 1 else 40000
    generator = sys.argv[2] if len(sys.argv) > 2 else "build/bin/generate_tube"
    tubes = []
    with tempfile.TemporaryDirectory() as folder:
        for shape in ("knot", "bent"):
            path = os.path.join(folder, shape + ".off")
            subprocess.run([generator, shape, str(faces), path], check=True, capture_output=True)
            tubes.append(read_off(path))

    start, cpu = time.perf_counter(), time.process_time()
    serial = [cp.parameterize(v, f, threads=1) for v, f in tubes]
    serial_seconds, serial_cpu = time.perf_counter() - start, time.process_time() - cpu

    parallel = [None, None]

    def work(k):
        parallel[k] = cp.parameterize(*tubes[k], threads=1)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    start, cpu = time.perf_counter(), time.process_time()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    parallel_seconds, parallel_cpu = time.perf_counter() - start, time.process_time() - cpu

    same = all(np.array_equal(a.corner_uv, b.corner_uv) for a, b in zip(serial, parallel))
    print("tubes: knot and bent, %d faces each; one solver thread per map" % faces)
    # CPU over wall time: above 1 only when both threads computed at once
    print("one after the other: %.3f s (CPU %.3f s)" % (serial_seconds, serial_cpu))
    print("two threads:         %.3f s (CPU %.3f s, %.2f cores busy)" %
          (parallel_seconds, parallel_cpu, parallel_cpu / parallel_seconds))
    print("ratio (threads / serial): %.3f" % (parallel_seconds / serial_seconds))
    print("same maps: %s" % same)
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
