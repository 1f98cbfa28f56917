"""waterJetMicro (the report's microscale jets, 4.3) at the tiny level,
pore free. Checked:

- case2Refused: the report's Case 2 stress (30 MPa across the hole, the
  top free) is beyond Table 6's grain boundaries (ft 0.35 MPa, c 1.75
  MPa, phi 23): the run stops with a FatalIOError naming initialStress;
- envelopeRatio: the ratio it prints (the worst plane's stress over the
  Mohr-Coulomb strength, scanned in 1 degree steps) is the closed form's
  maximum of tau/(c - sigma_n tan phi) over Mohr's circle of (0, -30 MPa)
  within 0.1 %;
- stillStart: Case 2 at 2.5 MPa (inside the envelope) with no jet stays
  at rest over 2 us: kinetic energy below 1e-15 J/m (a 2.5 MPa unbalanced
  load gives ~3e-3 J/m, measured);
- reachedEnd, energyBalance: both jets to 60 us, |balance| within 1e-3 of
  the external work (measured 5e-5);
- confinementReduces: 2.5 MPa across the hole starts fewer cracks (the
  report's count: joints past the failure criterion) than none, by at
  least 1.5 times (measured 2.55 here, 1.76 at the coarse level, 140 us;
  the report: 7.3 times at 30 MPa);
- tensileReduces: and fewer tensile ones;
- porous (22 % void grains, Case 1, 20 us; the water of the enclosed
  pores held in them, fdem::poreChambers): porousReachedEnd,
  porousEnergyBalance (1e-3 of the external work: the pores' push is the
  gradient of their water's energy, booked as the water's work);
  poreWaterBooked: the water that entered the grain boundaries (flow.dat
  inflow) is what the fluid gave (coupling.dat waterToRock) and what the
  closed pores gave (closedPoreOutflow), 1e-8 of it at every output;
  poreBreakthrough: the pores gave water to the grain boundaries (> 1 %
  of the inflow; measured 12 %) and some stay closed, their water
  squeezed (max pressure > 0.1 MPa; measured 2.27 MPa at 20 us, 15
  closed).
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'lib'))
from foamCase import checks, rows  # noqa: E402

run = sys.argv[1]
c = checks('waterJetMicro')

# -- the report's Case 2 refused, and the envelope's number
c.refused('case2Refused', os.path.join(run, 'refused'), 'log.ibPimpleFoam',
          ['initialStress', "beyond the joints' strength", 'ft = 350000 Pa', 'c + max(0, -sigma_n) tan(phi)'],
          banner='FOAM FATAL IO ERROR')
text = open(os.path.join(run, 'refused', 'log.ibPimpleFoam')).read()
m = re.search(r'\(([0-9.eE+-]+) of it\)', text)
ft, coh, phi = 0.35e6, 1.75e6, math.radians(23)
C, R = -15e6, 15e6          # Mohr's circle of sigma_1 = 0, sigma_3 = -30 MPa
worst = 0.0
for i in range(200001):
    th = math.pi*i/200000
    n = C + R*math.cos(2*th)
    t = abs(R*math.sin(2*th))
    worst = max(worst, n/ft, t/(coh + max(0.0, -n)*math.tan(phi)))
if m:
    c.close('envelopeRatio', float(m.group(1)), worst, 1e-3)
else:
    c.true('envelopeRatio', False, 'no "(... of it)" in the refusal')

# -- at rest inside the envelope
e = rows(os.path.join(run, 'still'), 'energy')[-1]
c.true('stillStart', e['Time'] >= 0.999*2e-6 and e['kinetic'] <= 1e-15,
       f"no jet, {e['Time']*1e6:.2f} us: kinetic {e['kinetic']:.3g} J/m (tol 1e-15)")

# -- the jets
res = {}
for k in ('case1', 'case2'):
    cr = rows(os.path.join(run, k), 'cracks')[-1]
    en = rows(os.path.join(run, k), 'energy')[-1]
    res[k] = dict(time=cr['Time'],
                  started=cr['nCracks'] + cr['nDamaged'],
                  tensile=cr['nTensile'] + cr['nDamagedTensile'],
                  balance=abs(en['balance'])/max(abs(en['external']), 1e-30))
    c.true(f'{k}ReachedEnd', res[k]['time'] >= 0.995*6e-5,
           f"solid time {res[k]['time']*1e6:.2f} us vs 60 us")
    c.true(f'{k}EnergyBalance', res[k]['balance'] <= 1e-3,
           f"|balance| / external work {res[k]['balance']:.3g} (tol 1e-3)")
a, b = res['case1'], res['case2']
c.true('confinementReduces', a['started'] >= 1.5*b['started'] and b['started'] > 0,
       f"cracks started unconfined {a['started']:.0f}, 2.5 MPa {b['started']:.0f}: "
       f"{a['started']/max(b['started'], 1):.3g} times (>= 1.5, the confined > 0; the report 7.3 at 30 MPa)")
c.true('tensileReduces', a['tensile'] > b['tensile'],
       f"tensile started {a['tensile']:.0f} vs {b['tensile']:.0f}")

# -- the porous sample
pd = os.path.join(run, 'porous')
en = rows(pd, 'energy')[-1]
c.true('porousReachedEnd', en['Time'] >= 0.995*2e-5,
       f"solid time {en['Time']*1e6:.2f} us vs 20 us")
bal = abs(en['balance'])/max(abs(en['external']), 1e-30)
c.true('porousEnergyBalance', bal <= 1e-3,
       f"|balance| / external work {bal:.3g} (tol 1e-3)")
fl = {r['Time']: r for r in rows(pd, 'flow')}
cp = {r['Time']: r for r in rows(pd, 'coupling')}
common = sorted(set(fl) & set(cp))
worst = 0.0
for t in common:
    f, g = fl[t], cp[t]
    worst = max(worst, abs(f['inflow'] - g['waterToRock'] - f['closedPoreOutflow'])
                / max(abs(f['inflow']), 1e-30))
c.true('poreWaterBooked', len(common) > 10 and worst <= 1e-8,
       f"max |inflow - waterToRock - closedPoreOutflow|/inflow = {worst:.3g} over "
       f"{len(common)} outputs (tol 1e-8)")
last = rows(pd, 'flow')[-1]
share = last['closedPoreOutflow']/max(last['inflow'], 1e-30)
c.true('poreBreakthrough', share > 0.01 and last['nClosedPores'] > 0
       and last['maxClosedPorePressure'] > 1e5,
       f"the pores gave {share*100:.3g} % of the water in the grain boundaries (> 1 %), "
       f"{last['nClosedPores']:.0f} closed, up to {last['maxClosedPorePressure']/1e6:.3g} MPa (> 0.1)")
c.exit()
