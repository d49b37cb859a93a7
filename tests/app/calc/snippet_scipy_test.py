"""Runs `rotlab calc snippet Q --lang scipy` in SciPy: the quaternion and the Euler form must
both be the rotation rotlab means by Q (its matrix from `rotlab calc to-matrix Q --json`).
usage: snippet_scipy_test.py ROTLAB"""
import json
import subprocess
import sys

import numpy as np

rotlab = sys.argv[1]
for quat in ["0.3,-0.5,0.7,0.2", "1,0,0,0", "0,0,1,0", "0.5,0.5,0.5,0.5", "-0.1,0.9,0.2,-0.3"]:
    code = subprocess.run([rotlab, "calc", "snippet", quat, "--lang", "scipy"],
                          check=True, capture_output=True, text=True).stdout
    expected = np.array(json.loads(subprocess.run(
        [rotlab, "calc", "to-matrix", quat, "--json"],
        check=True, capture_output=True, text=True).stdout)["matrix"])
    scope = {}
    exec(code, scope)
    for name in ("q", "r"):
        got = scope[name].as_matrix()
        err = np.abs(got - expected).max()
        if err > 1e-14:
            print(f"{quat}: SciPy's {name} is {err:.3g} from rotlab's rotation\n{code}")
            sys.exit(1)
print("SciPy agrees with every snippet")
