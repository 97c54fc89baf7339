"""C7' on the line through two trial-mean points (in TRX)."""
from common import *
t = T('Movement_trial')
names = [l for l in t.c['labels'] if not l.startswith('*') and not l.endswith(('Angles', 'Angle', 'Force', 'Moment', 'Power', 'GRF', 'Mass', 'Floor'))]
M = {n: t.mean_loc('TRX', lambda i, n=n: t.P(n, i)) for n in names}
M['L5'] = t.mean_loc('TRX', t.L5)
res = []
ks = list(M)
for a in ks:
    for b in ks:
        if a >= b: continue
        P, Q = M[a], M[b]
        v = sub(Q, P); vv = dot(v, v)
        if vv < 1: continue
        s = dot(sub(C7P_MOV, P), v) / vv
        r = nrm(sub(C7P_MOV, add(P, sc(s, v))))
        res.append((r, s, a, b))
res.sort()
for r in res[:25]:
    print('resid %.3f t %.4f  %s -> %s' % r)
