"""Linear LSQ fit of the thorax COM (constant in TRX) from Vicon's CentreOfMass (Movement_trial).
Limbs, head (0.52 s_head along HED A) and pelvis (0.895*0.925*ihjc along PEL P) are known;
the residual r_i = (COM_vicon - sum known)/0.355 is the thorax COM per frame; its TRX-local
coordinates should be constant."""
import sys, os
from common import *
sys.path.insert(0, os.path.join(HERE, '..', 'segments_com'))
sys.path.insert(0, os.path.join(HERE, '..', 'kinetics'))
sys.path.insert(0, os.path.join(HERE, '..', 'force_plates'))
import segments_proto as sp

def thorax_local_series(path):
    md = sp.Model(path)
    out = []
    for i in range(md.nf):
        cs = md.coms(i, thorax=lambda j: [0.0, 0.0, 0.0])
        known = [0.0, 0.0, 0.0]
        for k, (m, p) in cs.items():
            if k != 'thorax':
                known = add(known, sc(m, p))
        th = sc(1 / 0.355, sub(md.P('CentreOfMass', i), known))
        out.append(md.loc('TRX', i, th))
    return md, out

if __name__ == '__main__':
    md, loc = thorax_local_series(DATA + 'Movement_trial.c3d')
    m = sc(1.0 / len(loc), [sum(c) for c in zip(*loc)])
    spread = max(nrm(sub(x, m)) for x in loc)
    print('thorax COM in TRX', fmt(m, 4), 'max spread %.1e mm' % spread)
    L5 = md.L5_trx
    c7p = sc(1 / 0.37, sub(m, sc(0.63, L5)))
    print("L5' (mean L5 in TRX)", fmt(L5, 4), " C7' = (COM - 0.63 L5')/0.37 =", fmt(c7p, 4))
    # per-frame C7 dependence?  thorax_i - m  vs  C7_i - mean C7
    c7 = [md.loc('TRX', i, md.P('C7', i)) for i in range(md.nf)]
    c7m = sc(1.0 / md.nf, [sum(c) for c in zip(*c7)])
    num = sum(dot(sub(loc[i], m), sub(c7[i], c7m)) for i in range(md.nf))
    den = sum(dot(sub(c7[i], c7m), sub(c7[i], c7m)) for i in range(md.nf))
    print('regression coefficient of thorax-COM wobble on C7 wobble: %.2e' % (num / den))
