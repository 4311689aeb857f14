"""The tableau of RK45 (Dormand and Prince's 5(4) pair) with Shampine's 4th-order dense output.

J. R. Dormand and P. J. Prince, "A family of embedded Runge-Kutta formulae", J. Comput. Appl. Math. 6 (1980)
19-26 (the coefficients of RK5(4)7M); the dense output P of L. F. Shampine, "Some practical Runge-Kutta
formulas", Math. Comp. 46 (1986) 135-150, in the form scipy's ``RK45`` uses: y(t + x h) = y + h sum_k Q_k x^(k+1)
with Q = K^T P. Written as the exact fractions of the papers; ``tests/test_rk45.py`` checks that they equal
scipy's floats and that they satisfy the order conditions.
"""

from fractions import Fraction as Fr

import numpy as np

N_STAGES = 6  # stages of a step; the 7th row of K is the FSAL evaluation at the new point

C_EXACT = (Fr(0), Fr(1, 5), Fr(3, 10), Fr(4, 5), Fr(8, 9), Fr(1))
A_EXACT = (
    (),
    (Fr(1, 5),),
    (Fr(3, 40), Fr(9, 40)),
    (Fr(44, 45), Fr(-56, 15), Fr(32, 9)),
    (Fr(19372, 6561), Fr(-25360, 2187), Fr(64448, 6561), Fr(-212, 729)),
    (Fr(9017, 3168), Fr(-355, 33), Fr(46732, 5247), Fr(49, 176), Fr(-5103, 18656)),
)
B_EXACT = (Fr(35, 384), Fr(0), Fr(500, 1113), Fr(125, 192), Fr(-2187, 6784), Fr(11, 84))
# the 5th-order solution minus the 4th-order one, over the 7 rows of K (the last: the FSAL evaluation)
E_EXACT = (Fr(-71, 57600), Fr(0), Fr(71, 16695), Fr(-71, 1920), Fr(17253, 339200), Fr(-22, 525), Fr(1, 40))
P_EXACT = (
    (Fr(1), Fr(-8048581381, 2820520608), Fr(8663915743, 2820520608), Fr(-12715105075, 11282082432)),
    (Fr(0), Fr(0), Fr(0), Fr(0)),
    (Fr(0), Fr(131558114200, 32700410799), Fr(-68118460800, 10900136933), Fr(87487479700, 32700410799)),
    (Fr(0), Fr(-1754552775, 470086768), Fr(14199869525, 1410260304), Fr(-10690763975, 1880347072)),
    (Fr(0), Fr(127303824393, 49829197408), Fr(-318862633887, 49829197408), Fr(701980252875, 199316789632)),
    (Fr(0), Fr(-282668133, 205662961), Fr(2019193451, 616988883), Fr(-1453857185, 822651844)),
    (Fr(0), Fr(40617522, 29380423), Fr(-110615467, 29380423), Fr(69997945, 29380423)),
)

C = np.array([float(c) for c in C_EXACT])
A = np.zeros((N_STAGES, N_STAGES - 1))
for _s, _row in enumerate(A_EXACT):
    A[_s, :len(_row)] = [float(a) for a in _row]
B = np.array([float(b) for b in B_EXACT])
E = np.array([float(e) for e in E_EXACT])
P = np.array([[float(p) for p in row] for row in P_EXACT])
