"""Shared helpers for the thorax C7' study (stdlib only)."""
import math, os, sys
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))
from c3dlite import read_c3d  # noqa: E402
sys.path.insert(0, os.path.join(HERE, '..', 'kinetics'))
sys.path.insert(0, os.path.join(HERE, '..', 'force_plates'))
from id_proto import sub, add, sc, dot, cross, nrm, unit, to_lab, to_loc  # noqa: E402,F401
DATA = os.path.join(HERE, '..', '..', '..', 'tests', 'data', 'vicon-pig') + os.sep

def lerp(a, b, k): return [a[j] + k * (b[j] - a[j]) for j in range(3)]
def mid(a, b): return lerp(a, b, 0.5)
def fmt(v, d=3): return '(' + ', '.join(('%.' + str(d) + 'f') % x for x in v) + ')'


class T:
    def __init__(self, name):
        self.c = read_c3d(DATA + name + '.c3d')
        self.idx = {l: j for j, l in enumerate(self.c['labels'])}
        self.nf = self.c['nf']
        self._fr = {}

    def has(self, n): return n in self.idx
    def P(self, n, i): return list(self.c['pts'][i][self.idx[n]][:3])

    def R(self, s, i):
        k = (s, i)
        if k not in self._fr:
            O = self.P(s + 'O', i)
            self._fr[k] = [unit(sub(self.P(s + a, i), O)) for a in 'ALP']
        return self._fr[k]

    def loc(self, s, i, p): return to_loc(self.R(s, i), sub(p, self.P(s + 'O', i)))
    def glob(self, s, i, v): return add(self.P(s + 'O', i), to_lab(self.R(s, i), v))
    def ihjc(self, i): return nrm(sub(self.P('LFEP', i), self.P('RFEP', i)))
    def L5(self, i): return add(self.P('PELO', i), sc(0.925 * self.ihjc(i), self.R('PEL', i)[2]))

    def mean_loc(self, s, fn, frames=None):
        fr = range(self.nf) if frames is None else frames
        acc = [0.0, 0.0, 0.0]
        n = 0
        for i in fr:
            acc = add(acc, self.loc(s, i, fn(i)))
            n += 1
        return sc(1.0 / n, acc)

C7P_MOV = [-133.5203, -6.2603, -106.7558]     # fitted C7' (segments_com)
