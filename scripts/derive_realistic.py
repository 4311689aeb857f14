"""An independent derivation of the tethered wing's realistic effects, checked symbolically (sympy).

Run it (``python scripts/derive_realistic.py``): every section prints its results and asserts the identities
it derives, so that a wrong step stops the script. ``scripts/derive_realistic.md`` gives the steps in words;
``tests/reference_realistic.py`` implements the results as plain numpy functions for the tests.

The model (2D, a plane): the wing is a point at r u_r, u_r = (cos th, sin th), u_th = k x u_r; the tether is
straight from the ground station at the origin, drum length l, reel speed l'. Wind V(t) (cos phi, sin phi),
uniform. The chord c = cos(beta) u_r - sin(beta) u_th, its normal n = k x c = sin(beta) u_r + cos(beta) u_th.
Added mass m_a n n^T; fluid impulse P = m_a n (n . u), u = v_wing - V; added-mass force F_am = -dP/dt.

Nothing here imports tetherwing: the derivation is from first principles.
"""

import sympy as sp

t = sp.symbols("t", real=True)
th, l, r, be, V, ph = (sp.Function(name, real=True)(t) for name in ("theta", "l", "r", "beta", "V", "phi"))
sig = sp.Function("sigma", real=True)(t)  # a material point of the line: its distance from the origin
m, m_a, mu, M, L_tot = sp.symbols("m m_a mu M L_tot", positive=True)
F_r, F_th, M_d, F_m, F_f, T_l = sp.symbols("F_r F_theta M_d F_m F_f T_l", real=True)
s = sp.symbols("s", nonnegative=True)
# plain symbols for the derivatives, once a result is formed
thd, thdd, ld, ldd, rd, rdd, bd, Vd, phd = sp.symbols("thd thdd ld ldd rd rdd bd Vd phd", real=True)
TH, LL, RR, BE, VV, PH = sp.symbols("theta l r beta V phi", real=True)


def k_cross(v):
    """k x v for an in-plane vector v (a 2-column Matrix) [same unit as v]."""
    return sp.Matrix([-v[1], v[0]])


def cross_z(a, b):
    """(a x b) . k of two in-plane vectors."""
    return a[0] * b[1] - a[1] * b[0]


def plain(expr):
    """Replace derivatives of the functions of t by the plain symbols (second derivatives first)."""
    rep = [(th.diff(t, 2), thdd), (l.diff(t, 2), ldd), (r.diff(t, 2), rdd),
           (th.diff(t), thd), (l.diff(t), ld), (r.diff(t), rd), (be.diff(t), bd), (V.diff(t), Vd), (ph.diff(t), phd),
           (th, TH), (l, LL), (r, RR), (be, BE), (V, VV), (ph, PH)]
    for a, b in rep:
        expr = expr.subs(a, b)
    return expr


def _trig_free(expr):
    """expr's numerator as a polynomial in sin and cos of each angle, reduced by sin^2 + cos^2 = 1 (fast test)."""
    e = sp.expand_trig(sp.expand(expr))
    reps, rules = {}, []
    for a in e.atoms(sp.sin, sp.cos):
        arg = a.args[0]
        if arg not in reps:
            reps[arg] = sp.symbols(f"S{len(reps)} C{len(reps)}", real=True)
            rules.append(reps[arg][0]**2 + reps[arg][1]**2 - 1)
    e = e.subs({f(arg): sym for arg, (sn, cs) in reps.items() for f, sym in ((sp.sin, sn), (sp.cos, cs))})
    num = sp.expand(sp.numer(sp.together(e)))
    for (sn, cs), rule in zip(reps.values(), rules):
        num = sp.expand(sp.rem(num, rule, sn))
    return num


def zero(expr, what):
    """Assert that expr is identically 0, and say so."""
    parts = list(expr) if isinstance(expr, sp.MatrixBase) else [expr]
    for part in parts:
        z = _trig_free(part)
        if z != 0:
            z = sp.simplify(sp.trigsimp(part))
        assert z == 0, f"{what}: residual {z}"
    print(f"  checked: {what}")


def show(name, expr):
    """Print a result."""
    print(f"  {name} = {expr}")


u_r = sp.Matrix([sp.cos(th), sp.sin(th)])
u_th = k_cross(u_r)
Vvec = V * sp.Matrix([sp.cos(ph), sp.sin(ph)])


def polar(v):
    """(radial, tangential) components of an in-plane vector."""
    return sp.expand(v.dot(u_r)), sp.expand(v.dot(u_th))


n_r, n_th = sp.sin(be), sp.cos(be)
c_vec = sp.cos(be) * u_r - sp.sin(be) * u_th
n_vec = sp.sin(be) * u_r + sp.cos(be) * u_th

print("0. Frames")
zero(n_vec - k_cross(c_vec), "n = k x c")
omega = th.diff(t) - be.diff(t)
zero(n_vec.diff(t) - omega * k_cross(n_vec), "n' = (theta' - beta') k x n: the normal turns at omega = theta' - beta'")
zero(n_vec.diff(t) + omega * c_vec, "k x n = -c, so n' = -omega c")
residual_issue = sp.simplify(plain(polar(n_vec.diff(t) - (th.diff(t) + be.diff(t)) * k_cross(n_vec))[1]))
show("n' - (theta' + beta') k x n, tangential (the issue's sign; not zero)", residual_issue)
assert residual_issue != 0

print("\n1. The line: material kinematics, tension, angular momentum, kinetic energy")
x_line = sig * u_r  # a material point: sigma' = l' (the whole line moves radially at the reel speed)
a_line = x_line.diff(t, 2).subs(sig.diff(t, 2), l.diff(t, 2)).subs(sig.diff(t), l.diff(t))
a_line_r, a_line_th = (plain(c.subs(sig, s)) for c in polar(a_line))
show("a_r(s)", a_line_r)
show("a_theta(s)", a_line_th)
zero(a_line_r - (ldd - s * thd**2), "a_r(s) = l'' - s theta'^2")
zero(a_line_th - (s * thdd + 2 * ld * thd), "a_theta(s) = s theta'' + 2 l' theta'")
# radial balance of an element (cross-flow drag has no radial component): dT/ds = mu a_r(s)
sv = sp.symbols("sv", nonnegative=True)
T_s = T_l - sp.integrate(mu * a_line_r.subs(s, sv), (sv, s, LL))
T_s = sp.expand(T_s)
show("T(s)", sp.collect(T_s, mu))
zero(T_s.diff(s) - mu * a_line_r, "dT/ds = mu (l'' - s theta'^2)")
T_0 = T_s.subs(s, 0)
show("T_0 = T(0)", T_0)
zero(T_0 - (T_l + mu * LL**2 * thd**2 / 2 - mu * LL * ldd), "T_0 = T_l + mu l^2 theta'^2 / 2 - mu l l''")
zero(T_s.diff(s, 2) + mu * thd**2, "d2T/ds2 = -mu theta'^2 <= 0: T concave, least tension min(T_0, T_l)")
s_star = sp.solve(T_s.diff(s), s)
show("stationary point of T(s) (a maximum)", s_star)
v_line_th = s * thd
H_line = sp.integrate(mu * s * v_line_th, (s, 0, LL))
show("H_line", H_line)
K_line = sp.integrate(mu * (ld**2 + (s * thd)**2) / 2, (s, 0, LL))
show("K_line", K_line)
# Reynolds transport on [0, l]: nothing crosses s = l (the end moves with the material); at s = 0 material
# enters at rate l' carrying no angular momentum (it is at the origin) and kinetic energy mu l'^2 / 2 per metre
H_line_t = (mu * l**3 * th.diff(t) / 3)
zero(plain(H_line_t.diff(t)) - sp.integrate(mu * s * a_line_th, (s, 0, LL)),
     "dH_line/dt = int mu s a_theta ds (the material entering at s = 0 brings none)")
K_line_t = mu * l * l.diff(t)**2 / 2 + mu * l**3 * th.diff(t)**2 / 6
zero(plain(K_line_t.diff(t)) - sp.integrate(mu * (ld * a_line_r + s * thd * a_line_th), (s, 0, LL))
     - mu * ld**3 / 2, "dK_line/dt = int mu v.a ds + mu l'^3 / 2 (the kinetic energy paid out with the material)")

print("\n2. Added mass: the force -dP/dt and its expansion")


def wing_kinematics(radius):
    """Velocity, acceleration, relative velocity u = v - V and its rate, of the wing at radius u_r."""
    v = radius.diff(t) * u_r + radius * th.diff(t) * u_th
    a = v.diff(t)
    u = v - Vvec
    return v, a, u, u.diff(t)


v_w, a_w, u_w, ud_w = wing_kinematics(r)
U_n = n_vec.dot(u_w)
U_c = c_vec.dot(u_w)
P = m_a * n_vec * U_n
F_am = -P.diff(t)
F_am_expanded = -m_a * (n_vec * n_vec.dot(ud_w) + n_vec.diff(t) * U_n + n_vec * n_vec.diff(t).dot(u_w))
zero(sp.simplify(F_am - F_am_expanded)[0], "F_am = -m_a [n (n.u') + n' (n.u) + n (n'.u)], x")
zero(sp.simplify(F_am - F_am_expanded)[1], "F_am = -m_a [n (n.u') + n' (n.u) + n (n'.u)], y")
F_am_compact = -m_a * n_vec * n_vec.dot(ud_w) + m_a * omega * (c_vec * U_n + n_vec * U_c)
zero(sp.simplify(F_am - F_am_compact)[0], "F_am = -m_a n (n.u') + m_a omega (c U_n + n U_c), x")
zero(sp.simplify(F_am - F_am_compact)[1], "F_am = -m_a n (n.u') + m_a omega (c U_n + n U_c), y")
# the Munk moment (Kirchhoff): the fluid's couple on the body about its own point, -(u x P) . k
M_munk = -cross_z(u_w, P)
zero(M_munk + m_a * U_n * U_c, "Munk moment M = -(u x P).k = -m_a U_n U_c")
T_f = m_a * U_n**2 / 2
zero(T_f.diff(t) - (-F_am.dot(u_w) - M_munk * omega),
     "dT_f/dt = -F_am.u - M omega: the body's push -F_am and the couple -M supply the fluid's energy")

print("\n3. Taut line, drum case (a): l'' prescribed")
v_t, a_t, u_t, ud_t = wing_kinematics(l)
U_n_t, U_c_t = n_vec.dot(u_t), c_vec.dot(u_t)
F_am_t = -(m_a * n_vec * U_n_t).diff(t)
Fam_r, Fam_th = (plain(c) for c in polar(F_am_t))
H_mech = m * l**2 * th.diff(t) + mu * l**3 * th.diff(t) / 3
# angular momentum of wing and line about the origin: the tension passes through it; the line's cross-flow
# drag has the moment M_d; the aerodynamic and added-mass forces act at the wing
ang = sp.expand(plain(H_mech.diff(t)) - (LL * (F_th + Fam_th) + M_d))
thdd_a = -ang.subs(thdd, 0) / ang.coeff(thdd)  # ang is linear in theta''
Vdot_vec = Vvec.diff(t)
nVd = plain(n_vec.dot(Vdot_vec))
Un, Uc = plain(U_n_t), plain(U_c_t)
nr, nth = sp.sin(BE), sp.cos(BE)
om = thd - bd
thdd_compact = ((F_th + M_d / LL - (2 * m + 2 * m_a * nth**2 + mu * LL) * ld * thd
                 - m_a * nr * nth * (ldd - LL * thd**2) + m_a * nth * nVd + m_a * om * (nth * Uc - nr * Un))
                / ((m + m_a * nth**2) * LL + mu * LL**2 / 3))
zero(thdd_a - thdd_compact, "theta'' (case a) in the compact form of the notes")
T_l_expr = F_r + Fam_r - m * (ldd - LL * thd**2)
Fam_r_compact = -m_a * nr * (nr * (ldd - LL * thd**2) + nth * (LL * thdd + 2 * ld * thd) - nVd) \
    + m_a * om * (nth * Un + nr * Uc)
zero(Fam_r - Fam_r_compact, "F_am . u_r = -m_a n_r (n.a - n.V') + m_a omega (n_theta U_n + n_r U_c)")
Fam_th_compact = -m_a * nth * (nr * (ldd - LL * thd**2) + nth * (LL * thdd + 2 * ld * thd) - nVd) \
    + m_a * om * (nth * Uc - nr * Un)
zero(Fam_th - Fam_th_compact, "F_am . u_theta = -m_a n_theta (n.a - n.V') + m_a omega (n_theta U_c - n_r U_n)")
show("n . V'", sp.simplify(nVd))
show("U_n = n . u", sp.simplify(Un))
show("U_c = c . u", sp.simplify(Uc))

print("\n4. Taut line, drum case (b): M l'' = T_0 - F_m - F_f")
T_0_expr = T_l_expr + mu * LL**2 * thd**2 / 2 - mu * LL * ldd
drum = sp.expand(M * ldd - (T_0_expr - F_m - F_f))
mass = sp.Matrix([[(m + m_a * nth**2) * LL**2 + mu * LL**3 / 3, m_a * nr * nth * LL],
                  [m_a * nr * nth * LL, M + m + m_a * nr**2 + mu * LL]])
R_th = (F_th + M_d / LL - (2 * m + 2 * m_a * nth**2 + mu * LL) * ld * thd + m_a * nr * nth * LL * thd**2
        + m_a * nth * nVd + m_a * om * (nth * Uc - nr * Un))
R_l = (F_r + (m + m_a * nr**2) * LL * thd**2 + mu * LL**2 * thd**2 / 2 - 2 * m_a * nr * nth * ld * thd
       + m_a * nr * nVd + m_a * om * (nth * Un + nr * Uc) - F_m - F_f)
# both equations are linear in (theta'', l''): compare them with mass . (theta'', l'') - (l R_theta, R_l) term by term
acc = sp.Matrix([thdd, ldd])
zero(ang - ((mass * acc)[0] - LL * R_th), "angular momentum balance = mass[0] . (theta'', l'') - l R_theta")
zero(drum - ((mass * acc)[1] - R_l), "drum's equation = mass[1] . (theta'', l'') - R_l")
zero(mass - mass.T, "the mass matrix is symmetric: that of the kinetic energy in (theta', l')")

print("\n   Lagrange's equations, a second route (mechanical kinetic energy, F + F_am as applied forces)")
# The closed system: wing, the line in the air, the line still wound on the drum (length L_tot - l, moving at the
# rim speed |l'|: its material leaves the drum tangentially, at the speed it then has along the line), the drum.
M_0 = sp.symbols("M_0", positive=True)
K_mech = (m * (l.diff(t)**2 + l**2 * th.diff(t)**2) / 2 + mu * L_tot * l.diff(t)**2 / 2
          + mu * l**3 * th.diff(t)**2 / 6 + M_0 * l.diff(t)**2 / 2)
q_th, q_l = sp.symbols("q_th q_l")
K_q = K_mech.subs({th.diff(t): q_th, l.diff(t): q_l})


def lagrange(coord, qdot):
    """d/dt dK/d(coord') - dK/d(coord) of the mechanical kinetic energy, in plain symbols."""
    dK = K_q.diff(qdot).subs({q_th: th.diff(t), q_l: l.diff(t)})
    return plain(dK.diff(t) - sp.diff(K_mech, coord))


eq_th = lagrange(th, q_th) - (LL * (F_th + Fam_th) + M_d)
eq_l = lagrange(l, q_l) - (F_r + Fam_r - F_m - F_f)
zero(eq_th - ang, "Lagrange's theta equation = the angular momentum balance")
zero(eq_l - drum.subs(M, M_0 + mu * (L_tot - LL)),
     "Lagrange's l equation = the drum's M l'' = T_0 - F_m - F_f with M = J/r_d^2 + mu (wound length)")
# With the fluid's kinetic energy in the Lagrangian (still fluid, V = 0), the theta equation gains the Munk moment:
# n depends on theta (the chord is at theta - beta), so a virtual rotation of the tether turns the wing with it
K_f0 = (m_a * U_n_t**2 / 2).subs({V: 0})
K_q_f = K_f0.subs({th.diff(t): q_th, l.diff(t): q_l})
lag_f_th = plain(K_q_f.diff(q_th).subs({q_th: th.diff(t), q_l: l.diff(t)}).diff(t) - sp.diff(K_f0, th))
munk_0 = plain(M_munk.subs(r, l)).subs({VV: 0})
zero(lag_f_th + plain(LL * Fam_th).subs({VV: 0, Vd: 0}) - (-munk_0),
     "Lagrange with the fluid's energy (V = 0): theta gains -M_munk, the couple the bridle holds (left out)")

print("\n5. Free flight (slack): (m I + m_a n n^T) a = F + m_a n (n.V') + m_a omega (c U_n + n U_c)")
Fam_r_f, Fam_th_f = (plain(c) for c in polar(F_am))
a_r_sym = rdd - RR * thd**2
a_th_sym = RR * thdd + 2 * rd * thd
Un_f, Uc_f = plain(U_n), plain(U_c)
nVd_f = plain(n_vec.dot(Vdot_vec))
b_r = F_r + m_a * nr * nVd_f + m_a * om * (nth * Un_f + nr * Uc_f)
b_th = F_th + m_a * nth * nVd_f + m_a * om * (nth * Uc_f - nr * Un_f)
nb = nr * b_r + nth * b_th
acc_r = (b_r - m_a / (m + m_a) * nr * nb) / m
acc_th = (b_th - m_a / (m + m_a) * nth * nb) / m
free_sol = {rdd: acc_r + RR * thd**2, thdd: (acc_th - 2 * rd * thd) / RR}
zero((m * a_r_sym - (F_r + Fam_r_f)).subs(free_sol), "m a = F + F_am, radial, at r'' = a_r + r theta'^2 with "
     "a = (b - m_a/(m+m_a) n (n.b)) / m")
zero((m * a_th_sym - (F_th + Fam_th_f)).subs(free_sol), "m a = F + F_am, tangential, at theta'' = "
     "(a_theta - 2 r' theta') / r")
A = sp.Matrix([[m + m_a * nr**2, m_a * nr * nth], [m_a * nr * nth, m + m_a * nth**2]])
zero(1 / A.inv()[0, 0] - m * (m + m_a) / (m + m_a * nth**2), "radial inertia of the free wing m (m+m_a)/(m+m_a n_th^2)")

print("\n6. The snap: Carnot (least kinetic energy of the velocity jump in the mass metric)")
rdm, thdm, ldm, thdp, ldp = sp.symbols("rdm thdm ldm thdp ldp", real=True)
dv_w = sp.Matrix([ldp - rdm, LL * (thdp - thdm)])  # the wing's jump (polar components), at r = l
line_post = mu * LL * ldp**2 / 2 + mu * LL**3 * thdp**2 / 6  # the line from rest into rigid motion
Phi_a = (dv_w.T * A * dv_w)[0] / 2 + line_post.subs(ldp, ldm)
# (a) prescribed drum speed: l'+ = l'-, only theta'+ is free
Phi_a = Phi_a.subs(ldp, ldm)
thdp_a = sp.solve(Phi_a.diff(thdp), thdp)[0]
thdp_a_compact = ((m + m_a * nth**2) * LL * thdm + m_a * nr * nth * (rdm - ldm)) / ((m + m_a * nth**2) * LL
                                                                                    + mu * LL**2 / 3)
zero(thdp_a - thdp_a_compact, "(a) theta'+ = [(m + m_a n_th^2) l theta'- + m_a n_r n_th (r'- - l')] / "
                              "[(m + m_a n_th^2) l + mu l^2 / 3]")
v_pre = sp.Matrix([rdm, LL * thdm])


def wing_H(vel):
    """Angular momentum of wing and fluid impulse about the origin, l (A v)_theta [kg m2 s-1] (V's part cancels)."""
    return LL * (A * vel)[1]


v_post_a = sp.Matrix([ldm, LL * thdp_a])
zero(wing_H(v_post_a) + mu * LL**3 * thdp_a / 3 - wing_H(v_pre),
     "(a) angular momentum of wing (with added mass) + line is conserved (the line was at rest)")
Pi_l_a = -(A * (v_post_a - v_pre))[0]
Pi_0_a = Pi_l_a - mu * LL * ldm
E_pre = (v_pre.T * A * v_pre)[0] / 2
Phi_full = (dv_w.T * A * dv_w)[0] / 2 + line_post  # no drum: l'+ is a coordinate of the jump here too
v_post_sym_a = sp.Matrix([ldp, LL * thdp])
E_post_full = (v_post_sym_a.T * A * v_post_sym_a)[0] / 2 + line_post
zero(E_pre - E_post_full - Phi_full + thdp * Phi_full.diff(thdp) + ldp * Phi_full.diff(ldp),
     "(a) E- - E+ - Phi = -q+ . grad Phi for any q+")
Pi_l_sym = -(A * (v_post_sym_a - v_pre))[0]
zero(Phi_full.diff(ldp) + (Pi_l_sym - mu * LL * ldp), "(a) dPhi/dl'+ = -(Pi_l - mu l l'+) = -Pi_0")
print("  so at theta'+ (dPhi/dtheta'+ = 0) and l'+ = l': kinetic energy before - after = lost + Pi_0 l'")
show("(a) Pi_l, tension impulse at the wing", sp.simplify(Pi_l_a))
zero(sp.simplify(Pi_l_a.subs(mu, 0) - (m * (m + m_a) / (m + m_a * nth**2)) * (rdm - ldm)),
     "(a) massless line: Pi_l = m (m + m_a) / (m + m_a n_th^2) (r'- - l')")
# (b) a drum of mass M: both free
Phi_b = (dv_w.T * A * dv_w)[0] / 2 + line_post + M * (ldp - ldm)**2 / 2
p_pre = sp.Matrix([(m + m_a * nth**2) * LL**2 * thdm + m_a * nr * nth * LL * rdm,
                   m_a * nr * nth * LL * thdm + (m + m_a * nr**2) * rdm + M * ldm])
q_post = mass.LUsolve(p_pre)  # mass . q'+ = the generalised momenta before (the line at rest)
sol_snap_b = {thdp: q_post[0], ldp: q_post[1]}
zero(Phi_b.diff(thdp).subs(sol_snap_b), "(b) mass . (theta'+, l'+) = momenta before: dPhi/dtheta'+ = 0")
zero(Phi_b.diff(ldp).subs(sol_snap_b), "(b) and dPhi/dl'+ = 0: the least kinetic energy of the jump")
v_post_b = sp.Matrix([sol_snap_b[ldp], LL * sol_snap_b[thdp]])
zero(wing_H(v_post_b) + mu * LL**3 * sol_snap_b[thdp] / 3 - wing_H(v_pre),
     "(b) angular momentum of wing (with added mass) + line is conserved")
# Energy of the jump, for any post velocity q+ = (theta'+, l'+) (the post velocities are linear in q+, the line was
# at rest): E- - E+ - Phi = -q+ . grad Phi, so at the stationary point the loss is Phi itself (Carnot)
v_post_sym = sp.Matrix([ldp, LL * thdp])
E_post_sym = (v_post_sym.T * A * v_post_sym)[0] / 2 + line_post + M * ldp**2 / 2
zero(E_pre + M * ldm**2 / 2 - E_post_sym - Phi_b + thdp * Phi_b.diff(thdp) + ldp * Phi_b.diff(ldp),
     "(b) E- - E+ - Phi = -q+ . grad Phi: kinetic energy before - after = lost = Phi at the snap (Carnot)")
Pi_0_b = M * (sol_snap_b[ldp] - ldm)
Pi_l_b = -(A * (v_post_b - v_pre))[0]
zero(Pi_l_b - mu * LL * sol_snap_b[ldp] - Pi_0_b, "(b) Pi_0 = Pi_l - mu l l'+ = M (l'+ - l'-)")
num = {m: 1.0, m_a: 1000 * sp.pi * (1 / 6)**2 / 4, BE: sp.rad(77)}
print(f"  water, beta = 77 deg, m_a = {float(num[m_a]):.3f} kg: m + m_a n_r^2 = "
      f"{float((m + m_a * nr**2).subs(num)):.2f} kg, m (m + m_a)/(m + m_a n_th^2) = "
      f"{float((m * (m + m_a) / (m + m_a * nth**2)).subs(num)):.2f} kg")

print("\n7. Energy and angular momentum identities (case b, general forces)")
v_t_p = [plain(c) for c in polar(v_t)]
E_t = (m * (l.diff(t)**2 + l**2 * th.diff(t)**2) / 2 + m_a * U_n_t**2 / 2 + K_line_t + M * l.diff(t)**2 / 2
       + Vvec.dot(m_a * n_vec * U_n_t))
dE = plain(E_t.diff(t))
T0_b = T_0_expr
power = (F_r * v_t_p[0] + F_th * v_t_p[1] + thd * M_d - (F_m + F_f) * ld + mu * ld**3 / 2
         + m_a * om * Un * Uc + plain(Vdot_vec.dot(m_a * n_vec * U_n_t)))
zero(dE - power - (thd * ang + ld * drum),
     "d/dt[K_wing + T_f + K_line + M l'^2/2 + V.P] = F.v + theta' M_d - (F_m + F_f) l' + mu l'^3/2 "
     "+ m_a omega U_n U_c + V'.P  (= theta' x angular balance + l' x drum's equation)")
E_t_nodrum = E_t - M * l.diff(t)**2 / 2
power_a = (F_r * v_t_p[0] + F_th * v_t_p[1] + thd * M_d - T_0_expr * ld + mu * ld**3 / 2
           + m_a * om * Un * Uc + plain(Vdot_vec.dot(m_a * n_vec * U_n_t)))
zero(plain(E_t_nodrum.diff(t)) - power_a - thd * ang,
     "case (a): d/dt[K_wing + T_f + K_line + V.P] = F.v + theta' M_d - T_0 l' + mu l'^3/2 + m_a omega U_n U_c + V'.P")
show("Munk power (the bridle's couple -M_munk times omega)", "m_a omega U_n U_c")
r_vec = l * u_r
H_tot = H_mech + cross_z(r_vec, m_a * n_vec * U_n_t)
zero((plain(H_tot.diff(t)) - (LL * F_th + M_d - plain(M_munk.subs(r, l)) + plain(cross_z(Vvec, m_a * n_vec * U_n_t))))
     - ang, "d/dt[H_wing+line + (r x P).k] = l F_theta + M_d - M_munk + (V x P).k")

print("\n8. The tether's cross-flow drag")
a_c, b_c, ll = sp.symbols("a b l", real=True)
G = a_c**2 * s**2 / 2 + 2 * a_c * b_c * s**3 / 3 + b_c**2 * s**4 / 4
zero(G.diff(s) - s * (a_c + b_c * s)**2, "G' = s (a + b s)^2, so int s |v| v ds = sum of sign x [G] over the pieces")
show("v_perp(s)", "-V sin(theta - phi) - s theta'  (a = -V sin(theta - phi), b = -theta')")
print("  M = 1/2 rho d C_D,t [sgn(a) G(s*) - sgn(a) G(0) + sgn(a + b l) (G(l) - G(s*))], s* = -a/b if 0 < s* < l")
x, p, q, psi = sp.symbols("x p q psi", real=True)
sg = sp.symbols("sigma", positive=True)
I_noflip = sp.integrate(sg * (x + sg)**2, (sg, 0, 1))
show("int_0^1 s (x + s)^2 ds (no sign change, x >= 0)", sp.expand(I_noflip))
ratio = (1 + x) * sp.sqrt((1 + x)**2 + (p * sp.cos(psi) - q)**2) / 4 / I_noflip
show("lumped / exact moment, x = V sin(theta - phi)/(l theta'), p = V/(l theta'), q = l'/(l theta')", ratio)
zero(ratio.subs({x: 0, p: 0, q: 0}) - 1, "the quarter is exact with l' = 0 in still air")
ser = sp.series(ratio.subs({x: p * sp.sin(psi), q: 0}), p, 0, 2).removeO()
show("to first order in p (q = 0)", sp.simplify(ser))
zero(sp.simplify(ser - (1 - 2 * p * sp.sin(psi) / 3)), "lumped / exact = 1 - (2/3) (V/(l theta')) sin(theta - phi)")
ser_q = sp.series(ratio.subs({x: 0, p: 0}), q, 0, 3).removeO()
zero(sp.simplify(ser_q - (1 + q**2 / 2)), "still air, reeling: lumped / exact = sqrt(1 + q^2) = 1 + q^2/2 + ...")
# with a sign change inside (-1 < x < 0, v_perp = 0 at s/l = -x): I = G(1) - 2 G(-x), and I = -G(1) for x <= -1
G1 = G.subs({a_c: x, b_c: 1})
I_flip = sp.integrate(-sg * (x + sg)**2, (sg, 0, -x)) + sp.integrate(sg * (x + sg)**2, (sg, -x, 1))
zero(I_flip - (G1.subs(s, 1) - 2 * G1.subs(s, -x)), "-1 < x < 0: I = G(1) - 2 G(-x)")
zero(I_flip - (x**2 / 2 + 2 * x / 3 + sp.Rational(1, 4) - x**4 / 6), "-1 < x < 0: I = x^2/2 + 2x/3 + 1/4 - x^4/6")
lumped_n = (1 + x) * sp.sqrt((1 + x)**2 + (p * sp.cos(psi) - q)**2) / 4


def quarter_ratio(pv, psiv, qv):
    """lumped / exact moment at p = V/(l theta'), psi = theta - phi, q = l'/(l theta') (theta' > 0)."""
    xv = pv * sp.sin(psiv)
    if xv >= 0:
        exact = I_noflip.subs(x, xv)
    elif xv > -1:
        exact = I_flip.subs(x, xv)
    else:
        exact = -I_noflip.subs(x, xv)
    return float(lumped_n.subs({x: xv, p: pv, psi: psiv, q: qv}) / exact)


print("  lumped / exact moment (theta' > 0), by p = V/(l theta'), theta - phi and q = l'/(l theta'):")
print("      p   theta-phi[deg]   q=-0.5     q=0  q=+0.25")
for pv in (0.0, 0.1, 0.3, 0.5):
    for deg in (-45, 0, 45):
        print(f"  {pv:5.2f}   {deg:14d}" + "".join(f" {quarter_ratio(pv, sp.rad(deg), qv):8.3f}"
                                               for qv in (-0.5, 0.0, 0.25)))
print("  at rest in the wind (theta' = 0): exact 1/2 rho d C (V sin)^2 l^2 / 2 sgn, lumped / exact = 1 / (2 |sin|)")
print("  lumped's radial force 1/2 rho C d (l/4) |v_a| (v_a . u_r): the distributed drag has none")
print("\nEvery identity checked.")
