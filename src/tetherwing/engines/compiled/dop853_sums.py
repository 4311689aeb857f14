"""DOP853's tableau sums with the coefficients written out (generated: scripts/write_dop853_sums.py; do not edit).

Each function is a sum of ``dop853``'s step written term by term in the order of the loop over the stages it
replaces, zero coefficients left out, the coefficients as literals of ``engines.dop853_tableau``: the same
numbers bit for bit, with fewer multiplications and no loads of the tableau.
"""

from ...physics.jit import inlined, kernel


@kernel
def step_stage(s, y, h, K, ytmp):
    """ytmp = y + h sum_j A[s, j] K[j]: the state at which stage s of a step, s in 1..11 is evaluated."""
    n = y.shape[0]
    if s == 1:
        for i in range(n):
            acc = 0.0
            acc += 0.05260015195876773 * K[0, i]
            ytmp[i] = y[i] + h * acc
    elif s == 2:
        for i in range(n):
            acc = 0.0
            acc += 0.0197250569845379 * K[0, i]
            acc += 0.0591751709536137 * K[1, i]
            ytmp[i] = y[i] + h * acc
    elif s == 3:
        for i in range(n):
            acc = 0.0
            acc += 0.02958758547680685 * K[0, i]
            acc += 0.08876275643042054 * K[2, i]
            ytmp[i] = y[i] + h * acc
    elif s == 4:
        for i in range(n):
            acc = 0.0
            acc += 0.2413651341592667 * K[0, i]
            acc += -0.8845494793282861 * K[2, i]
            acc += 0.924834003261792 * K[3, i]
            ytmp[i] = y[i] + h * acc
    elif s == 5:
        for i in range(n):
            acc = 0.0
            acc += 0.037037037037037035 * K[0, i]
            acc += 0.17082860872947386 * K[3, i]
            acc += 0.12546768756682242 * K[4, i]
            ytmp[i] = y[i] + h * acc
    elif s == 6:
        for i in range(n):
            acc = 0.0
            acc += 0.037109375 * K[0, i]
            acc += 0.17025221101954405 * K[3, i]
            acc += 0.06021653898045596 * K[4, i]
            acc += -0.017578125 * K[5, i]
            ytmp[i] = y[i] + h * acc
    elif s == 7:
        for i in range(n):
            acc = 0.0
            acc += 0.03709200011850479 * K[0, i]
            acc += 0.17038392571223998 * K[3, i]
            acc += 0.10726203044637328 * K[4, i]
            acc += -0.015319437748624402 * K[5, i]
            acc += 0.008273789163814023 * K[6, i]
            ytmp[i] = y[i] + h * acc
    elif s == 8:
        for i in range(n):
            acc = 0.0
            acc += 0.6241109587160757 * K[0, i]
            acc += -3.3608926294469414 * K[3, i]
            acc += -0.868219346841726 * K[4, i]
            acc += 27.59209969944671 * K[5, i]
            acc += 20.154067550477894 * K[6, i]
            acc += -43.48988418106996 * K[7, i]
            ytmp[i] = y[i] + h * acc
    elif s == 9:
        for i in range(n):
            acc = 0.0
            acc += 0.47766253643826434 * K[0, i]
            acc += -2.4881146199716677 * K[3, i]
            acc += -0.590290826836843 * K[4, i]
            acc += 21.230051448181193 * K[5, i]
            acc += 15.279233632882423 * K[6, i]
            acc += -33.28821096898486 * K[7, i]
            acc += -0.020331201708508627 * K[8, i]
            ytmp[i] = y[i] + h * acc
    elif s == 10:
        for i in range(n):
            acc = 0.0
            acc += -0.9371424300859873 * K[0, i]
            acc += 5.186372428844064 * K[3, i]
            acc += 1.0914373489967295 * K[4, i]
            acc += -8.149787010746927 * K[5, i]
            acc += -18.52006565999696 * K[6, i]
            acc += 22.739487099350505 * K[7, i]
            acc += 2.4936055526796523 * K[8, i]
            acc += -3.0467644718982196 * K[9, i]
            ytmp[i] = y[i] + h * acc
    elif s == 11:
        for i in range(n):
            acc = 0.0
            acc += 2.273310147516538 * K[0, i]
            acc += -10.53449546673725 * K[3, i]
            acc += -2.0008720582248625 * K[4, i]
            acc += -17.9589318631188 * K[5, i]
            acc += 27.94888452941996 * K[6, i]
            acc += -2.8589982771350235 * K[7, i]
            acc += -8.87285693353063 * K[8, i]
            acc += 12.360567175794303 * K[9, i]
            acc += 0.6433927460157636 * K[10, i]
            ytmp[i] = y[i] + h * acc


@kernel
def dense_stage(s, y, h, K, ytmp):
    """ytmp = y + h sum_j A[s, j] K[j]: the state at which stage s of the dense output, s in 13..15 is evaluated."""
    n = y.shape[0]
    if s == 13:
        for i in range(n):
            acc = 0.0
            acc += 0.056167502283047954 * K[0, i]
            acc += 0.25350021021662483 * K[6, i]
            acc += -0.2462390374708025 * K[7, i]
            acc += -0.12419142326381637 * K[8, i]
            acc += 0.15329179827876568 * K[9, i]
            acc += 0.00820105229563469 * K[10, i]
            acc += 0.007567897660545699 * K[11, i]
            acc += -0.008298 * K[12, i]
            ytmp[i] = y[i] + h * acc
    elif s == 14:
        for i in range(n):
            acc = 0.0
            acc += 0.03183464816350214 * K[0, i]
            acc += 0.028300909672366776 * K[5, i]
            acc += 0.053541988307438566 * K[6, i]
            acc += -0.05492374857139099 * K[7, i]
            acc += -0.00010834732869724932 * K[10, i]
            acc += 0.0003825710908356584 * K[11, i]
            acc += -0.00034046500868740456 * K[12, i]
            acc += 0.1413124436746325 * K[13, i]
            ytmp[i] = y[i] + h * acc
    elif s == 15:
        for i in range(n):
            acc = 0.0
            acc += -0.42889630158379194 * K[0, i]
            acc += -4.697621415361164 * K[5, i]
            acc += 7.683421196062599 * K[6, i]
            acc += 4.06898981839711 * K[7, i]
            acc += 0.3567271874552811 * K[8, i]
            acc += -0.0013990241651590145 * K[12, i]
            acc += 2.9475147891527724 * K[13, i]
            acc += -9.15095847217987 * K[14, i]
            ytmp[i] = y[i] + h * acc


@inlined
def new_state(y, h, K, y_new):
    """y_new = y + h sum_j B[j] K[j] over the 12 stages."""
    for i in range(y.shape[0]):
        acc = 0.0
        acc += 0.054293734116568765 * K[0, i]
        acc += 4.450312892752409 * K[5, i]
        acc += 1.8915178993145003 * K[6, i]
        acc += -5.801203960010585 * K[7, i]
        acc += 0.3111643669578199 * K[8, i]
        acc += -0.1521609496625161 * K[9, i]
        acc += 0.20136540080403034 * K[10, i]
        acc += 0.04471061572777259 * K[11, i]
        y_new[i] = y[i] + h * acc


@inlined
def error_sums(K, i):
    """(sum_j E5[j] K[j, i], sum_j E3[j] K[j, i]) over the 13 stages: the two error estimates."""
    acc = 0.0
    acc += 0.01312004499419488 * K[0, i]
    acc += -1.2251564463762044 * K[5, i]
    acc += -0.4957589496572502 * K[6, i]
    acc += 1.6643771824549864 * K[7, i]
    acc += -0.35032884874997366 * K[8, i]
    acc += 0.3341791187130175 * K[9, i]
    acc += 0.08192320648511571 * K[10, i]
    acc += -0.022355307863886294 * K[11, i]
    s5 = acc
    acc = 0.0
    acc += -0.18980075407240762 * K[0, i]
    acc += 4.450312892752409 * K[5, i]
    acc += 1.8915178993145003 * K[6, i]
    acc += -5.801203960010585 * K[7, i]
    acc += -0.4226823213237919 * K[8, i]
    acc += -0.1521609496625161 * K[9, i]
    acc += 0.20136540080403034 * K[10, i]
    acc += 0.02265179219836082 * K[11, i]
    return s5, acc


@inlined
def dense_sums(K, i, h, F):
    """F[3 + r, i] = h sum_j D[r, j] K[j, i] for the four rows of the dense output."""
    acc = 0.0
    acc += -8.428938276109013 * K[0, i]
    acc += 0.5667149535193777 * K[5, i]
    acc += -3.0689499459498917 * K[6, i]
    acc += 2.38466765651207 * K[7, i]
    acc += 2.117034582445028 * K[8, i]
    acc += -0.871391583777973 * K[9, i]
    acc += 2.2404374302607883 * K[10, i]
    acc += 0.6315787787694688 * K[11, i]
    acc += -0.08899033645133331 * K[12, i]
    acc += 18.148505520854727 * K[13, i]
    acc += -9.194632392478356 * K[14, i]
    acc += -4.436036387594894 * K[15, i]
    F[3, i] = h * acc
    acc = 0.0
    acc += 10.427508642579134 * K[0, i]
    acc += 242.28349177525817 * K[5, i]
    acc += 165.20045171727028 * K[6, i]
    acc += -374.5467547226902 * K[7, i]
    acc += -22.113666853125306 * K[8, i]
    acc += 7.733432668472264 * K[9, i]
    acc += -30.674084731089398 * K[10, i]
    acc += -9.332130526430229 * K[11, i]
    acc += 15.697238121770845 * K[12, i]
    acc += -31.139403219565178 * K[13, i]
    acc += -9.35292435884448 * K[14, i]
    acc += 35.81684148639408 * K[15, i]
    F[4, i] = h * acc
    acc = 0.0
    acc += 19.985053242002433 * K[0, i]
    acc += -387.0373087493518 * K[5, i]
    acc += -189.17813819516758 * K[6, i]
    acc += 527.8081592054236 * K[7, i]
    acc += -11.57390253995963 * K[8, i]
    acc += 6.8812326946963 * K[9, i]
    acc += -1.0006050966910838 * K[10, i]
    acc += 0.7777137798053443 * K[11, i]
    acc += -2.778205752353508 * K[12, i]
    acc += -60.19669523126412 * K[13, i]
    acc += 84.32040550667716 * K[14, i]
    acc += 11.99229113618279 * K[15, i]
    F[5, i] = h * acc
    acc = 0.0
    acc += -25.69393346270375 * K[0, i]
    acc += -154.18974869023643 * K[5, i]
    acc += -231.5293791760455 * K[6, i]
    acc += 357.6391179106141 * K[7, i]
    acc += 93.40532418362432 * K[8, i]
    acc += -37.45832313645163 * K[9, i]
    acc += 104.0996495089623 * K[10, i]
    acc += 29.8402934266605 * K[11, i]
    acc += -43.53345659001114 * K[12, i]
    acc += 96.32455395918828 * K[13, i]
    acc += -39.17726167561544 * K[14, i]
    acc += -149.72683625798564 * K[15, i]
    F[6, i] = h * acc
