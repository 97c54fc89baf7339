"""Family 1: C7' = trial mean in TRX of (C7 + k u_i), u_i = unit(Q - P) for point pairs; k free."""
from common import *
t = T('Movement_trial')
nf = t.nf
names = [l for l in t.c['labels'] if not l.startswith('*') and not l.endswith(('Angles', 'Angle', 'Force', 'Moment', 'Power', 'GRF', 'Mass', 'Floor'))]
def derived(i):
    P = t.P
    d = {n: P(n, i) for n in names}
    d['Fh'] = mid(P('LFHD', i), P('RFHD', i)); d['Bh'] = mid(P('LBHD', i), P('RBHD', i))
    d['Lh'] = mid(P('LFHD', i), P('LBHD', i)); d['Rh'] = mid(P('RFHD', i), P('RBHD', i))
    d['Hc'] = mid(d['Fh'], d['Bh']); d['L5'] = t.L5(i)
    d['U'] = mid(P('CLAV', i), P('C7', i)); d['Lo'] = mid(P('STRN', i), P('T10', i))
    d['Fw'] = mid(P('CLAV', i), P('STRN', i)); d['Bk'] = mid(P('C7', i), P('T10', i))
    d['SHOm'] = mid(P('LSHO', i), P('RSHO', i)); d['SJCm'] = mid(P('LCLO', i), P('RCLO', i))
    d['HJCm'] = P('PELO', i)
    return d
D = [derived(i) for i in range(nf)]
keys = list(D[0].keys())
c7m = t.mean_loc('TRX', lambda i: t.P('C7', i))
target = sub(C7P_MOV, c7m)
print('target d', fmt(target), nrm(target))
res = []
Rs = [t.R('TRX', i) for i in range(nf)]
for a in keys:
    for b in keys:
        if a == b: continue
        m = [0.0, 0.0, 0.0]
        ok = True
        for i in range(nf):
            v = sub(D[i][b], D[i][a]); n = nrm(v)
            if n < 1e-6: ok = False; break
            m = add(m, sc(1.0 / n, to_loc(Rs[i], v)))
        if not ok: continue
        m = sc(1.0 / nf, m)
        # also lab axes handled separately
        mm = dot(m, m)
        if mm < 1e-12: continue
        k = dot(target, m) / mm
        r = nrm(sub(target, sc(k, m)))
        res.append((r, k, a, b, nrm(m)))
# lab axes
for ax in range(3):
    e = [0.0, 0.0, 0.0]; e[ax] = 1.0
    m = sc(1.0 / nf, [sum(x) for x in zip(*[to_loc(Rs[i], e) for i in range(nf)])])
    k = dot(target, m) / dot(m, m)
    res.append((nrm(sub(target, sc(k, m))), k, 'lab', 'XYZ'[ax], nrm(m)))
# segment axes
for s in ('PEL', 'HED', 'TRX', 'LCL', 'RCL', 'LHU', 'RHU', 'LFE', 'RFE'):
    for ax in range(3):
        m = sc(1.0 / nf, [sum(x) for x in zip(*[to_loc(Rs[i], t.R(s, i)[ax]) for i in range(nf)])])
        k = dot(target, m) / dot(m, m)
        res.append((nrm(sub(target, sc(k, m))), k, s, 'ALP'[ax], nrm(m)))
res.sort()
import sys
if "--c7" in sys.argv:
    res = [r for r in res if r[2] in ("C7","lab","HED","PEL","TRX","LCL","RCL","LHU","RHU","LFE","RFE") or r[3]=="C7"]
import sys
if "--k" in sys.argv:
    kk = float(sys.argv[sys.argv.index("--k") + 1]); res = [r for r in res if abs(abs(r[1]) - kk) < 0.7]
for r in res[:40]:
    print('resid %.3f  k %.3f  %s -> %s  |mean u| %.3f' % r)
