# tests/math: owned by the math work
