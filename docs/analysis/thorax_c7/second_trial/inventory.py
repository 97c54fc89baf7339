#!/usr/bin/env python3
"""Inventory of every C3D under /work/shared/data and /work/main/tests/data: Vicon PiG outputs
(CentreOfMass, TRXO/TRXA, LCLO, NeckMoment, HEDO) and markers.  stdlib only."""
import os, sys, hashlib, traceback
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..'))
from c3dlite import read_c3d

ROOTS = ['/work/shared/data', '/work/main/tests/data']
KEYS = ['CentreOfMass', 'TRXO', 'TRXA', 'LCLO', 'HEDO', 'C7']   # + any *NeckMoment label
UPPER = ['LFHD', 'RFHD', 'LBHD', 'RBHD', 'C7', 'T10', 'CLAV', 'STRN', 'RBAK', 'LSHO', 'RSHO',
         'LELB', 'RELB', 'LWRA', 'LWRB', 'RWRA', 'RWRB', 'LFIN', 'RFIN']
LOWER = ['LASI', 'RASI', 'LPSI', 'RPSI', 'SACR', 'LTHI', 'RTHI', 'LKNE', 'RKNE', 'LTIB', 'RTIB',
         'LANK', 'RANK', 'LHEE', 'RHEE', 'LTOE', 'RTOE']
SEGS = ['PELO', 'LFEO', 'RFEO', 'LTIO', 'RTIO', 'LFOO', 'RFOO', 'HEDO', 'TRXO', 'LCLO', 'RCLO',
        'LHUO', 'RHUO', 'LRAO', 'RRAO', 'LHNO', 'RHNO']

def strip(l):  # strip a subject prefix "Name:" if any
    return l.split(':', 1)[1] if ':' in l else l

files = []
for r in ROOTS:
    for d, _, fs in os.walk(r):
        for f in fs:
            if f.lower().endswith('.c3d'):
                files.append(os.path.join(d, f))
files.sort()
seen = {}
for p in files:
    h = hashlib.md5(open(p, 'rb').read()).hexdigest()
    dup = seen.get(h)
    seen.setdefault(h, p)
    if dup:
        print('%s  == identical to %s' % (p, dup))
        continue
    try:
        c = read_c3d(p)
    except BaseException as e:
        print('%s  UNREADABLE by c3dlite: %s: %s' % (p, type(e).__name__, str(e)[:120]))
        continue
    labs = [strip(l).strip() for l in c['labels']]
    s = set(labs)
    has = [k for k in KEYS if k in s] + [l for l in labs if l.endswith('NeckMoment')]
    up = [m for m in UPPER if m in s]
    lo = [m for m in LOWER if m in s]
    sg = [m for m in SEGS if m in s]
    subj = sorted({l.split(':', 1)[0] for l in c['labels'] if ':' in l})
    outs = [l for l in labs if l.endswith(('Moment', 'Force', 'Power', 'Angles'))]
    print('%s  proc=%d rate=%g nf=%d npts=%d subj=%s' % (p, c['proc'], c['rate'], c['nf'], len(labs), subj))
    print('    keys: %s' % (has or 'none'))
    print('    lower markers %d/%d, upper markers %d/%d %s' % (len(lo), len(LOWER), len(up), len(UPPER),
          ('missing ' + ','.join(m for m in UPPER if m not in s)) if 0 < len(up) < len(UPPER) else ''))
    print('    segment origins %d/%d; outputs (Angles/Force/Moment/Power) %d' % (len(sg), len(SEGS), len(outs)))
    if len(lo) + len(up) < 5:
        print('    labels: %s' % ' '.join(labs[:40]) + (' ...' if len(labs) > 40 else ''))
