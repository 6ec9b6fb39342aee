"""The Coq prelude written at the top of every exported file.

Every exported ``.v`` file is self-contained (it can be checked alone with ``coqc file.v``), so the
few generic lemmas and tactics the generated proofs use are repeated in each file and re-checked
by coqc every time.  Nothing here is assumed: each lemma has its own proof, and no ``Admitted``,
``admit``, ``Axiom`` or ``Parameter`` appears (the checker refuses files that contain one).

The lemmas
----------
``dsm_iff_lt/le/eq``
    ``0 < m``, ``c - d = m (a - b) + r`` and ``r = 0`` give ``a < b <-> c < d`` (same for ``<=``;
    for ``=`` it is enough that ``m <> 0``).  This is the one reduction step "multiply by a
    positive factor and rearrange": clearing a positive denominator, dividing by a positive
    constant, moving terms across.  ``r`` carries the algebraic relations (``sqrt(e)^2 = e``,
    defining equations) that the rearrangement needs.
``dsm_sq_lt_iff/le``
    for ``0 <= a, b``: ``a < b <-> a^2 < b^2`` (the squared form is equivalent to the original).
``dsm_lt_of_sq`` / ``dsm_le_of_sq``
    for ``0 <= a, b``: ``a^2 = c``, ``b^2 = d`` and ``c < d`` give ``a < b`` (``<=`` likewise):
    an inequality with roots and absolute values through its squared, rational form.
``dsm_part_lt`` / ``dsm_part_le``
    ``a < c``, ``0 <= d`` and ``b = c + d`` give ``a < b``: a non-negative part of the larger
    side dropped.
``dsm_lt_of_pos`` / ``dsm_le_of_nonneg``
    ``b - a = p`` and ``0 < p`` give ``a < b``.
``dsm_eq_by_num``
    ``D <> 0``, ``L - R = N / D`` and ``N = 0`` give ``L = R``: an identity that holds only modulo
    relations (``N`` is written as a combination of them).
``dsm_nz_factor``
    a factor of a non-zero product is non-zero.
``dsm_sgn``
    the sign function (``-1, 0, 1``), used only by statements that contain ``sign``;
    ``dsm_sgn_cases`` splits on it (and on ``Rabs``) when a counterexample is evaluated.

The tactics
-----------
``dsm_pos``, ``dsm_nonneg``, ``dsm_nz`` prove ``0 < e``, ``0 <= e`` and ``e <> 0`` by following the
structure of ``e`` (products, quotients, powers, ``sqrt``, ``PI``, ``Rabs``), with ``lra``/``nra``
on the polynomial leaves; ``dsm_nz`` also uses any hypothesis ``F <> 0`` whose polynomial is a
constant multiple of the goal's (``field`` states its side conditions in a normal form of its
own, so they rarely match a hypothesis syntactically).
"""

PRELUDE = r"""Require Import Reals Lra Psatz Setoid.
Open Scope R_scope.

Definition dsm_sgn (x : R) : R := if Rlt_dec x 0 then -1 else if Rlt_dec 0 x then 1 else 0.

Lemma dsm_iff_lt : forall a b c d m r : R,
  0 < m -> c - d = m * (a - b) + r -> r = 0 -> (a < b <-> c < d).
Proof. intros a b c d m r Hm He Hr. rewrite Hr in He. split; intro H; nra. Qed.

Lemma dsm_iff_le : forall a b c d m r : R,
  0 < m -> c - d = m * (a - b) + r -> r = 0 -> (a <= b <-> c <= d).
Proof. intros a b c d m r Hm He Hr. rewrite Hr in He. split; intro H; nra. Qed.

Lemma dsm_iff_eq : forall a b c d m r : R,
  m <> 0 -> c - d = m * (a - b) + r -> r = 0 -> (a = b <-> c = d).
Proof.
  intros a b c d m r Hm He Hr. rewrite Hr, Rplus_0_r in He. split; intro H.
  - rewrite H in He. lra.
  - assert (Hz : m * (a - b) = 0) by lra.
    destruct (Rmult_integral _ _ Hz) as [Hm0 | Hab]; [contradiction | lra].
Qed.

Lemma dsm_sq_lt_iff : forall a b : R, 0 <= a -> 0 <= b -> (a < b <-> a ^ 2 < b ^ 2).
Proof. intros a b Ha Hb. split; intro H; nra. Qed.

Lemma dsm_sq_le_iff : forall a b : R, 0 <= a -> 0 <= b -> (a <= b <-> a ^ 2 <= b ^ 2).
Proof. intros a b Ha Hb. split; intro H; nra. Qed.

Lemma dsm_lt_of_sq : forall a b c d : R,
  0 <= a -> 0 <= b -> Rsqr a = c -> Rsqr b = d -> c < d -> a < b.
Proof. intros a b c d Ha Hb Hc Hd H. subst. apply Rsqr_incrst_0; assumption. Qed.

Lemma dsm_le_of_sq : forall a b c d : R,
  0 <= a -> 0 <= b -> Rsqr a = c -> Rsqr b = d -> c <= d -> a <= b.
Proof. intros a b c d Ha Hb Hc Hd H. subst. apply Rsqr_incr_0; assumption. Qed.

Lemma dsm_part_lt : forall a b c d : R, a < c -> 0 <= d -> b = c + d -> a < b.
Proof. intros. lra. Qed.

Lemma dsm_part_le : forall a b c d : R, a <= c -> 0 <= d -> b = c + d -> a <= b.
Proof. intros. lra. Qed.

Lemma dsm_lt_of_pos : forall a b p : R, b - a = p -> 0 < p -> a < b.
Proof. intros. lra. Qed.

Lemma dsm_le_of_nonneg : forall a b p : R, b - a = p -> 0 <= p -> a <= b.
Proof. intros. lra. Qed.

Lemma dsm_eq_by_num : forall L R N D : R, D <> 0 -> L - R = N / D -> N = 0 -> L = R.
Proof. intros L R N D HD He HN. rewrite HN in He. unfold Rdiv in He. lra. Qed.

Lemma dsm_nz_factor : forall p a b : R, p = a * b -> p <> 0 -> b <> 0.
Proof. intros p a b He Hp Hb. apply Hp. rewrite He, Hb. ring. Qed.

Lemma dsm_nz_mod : forall q p r : R, q = p + r -> r = 0 -> p <> 0 -> q <> 0.
Proof. intros q p r Hq Hr Hp. rewrite Hq, Hr, Rplus_0_r. exact Hp. Qed.

Lemma dsm_sq_pos : forall x : R, x <> 0 -> 0 < x ^ 2.
Proof. intros x Hx. rewrite <- Rsqr_pow2. apply Rsqr_pos_lt. exact Hx. Qed.

Lemma dsm_nz_of_pos : forall x : R, 0 < x -> x <> 0.
Proof. intros. lra. Qed.

Lemma dsm_nz_of_neg : forall x : R, x < 0 -> x <> 0.
Proof. intros. lra. Qed.

Ltac dsm_nz_ctx :=
  match goal with
  | H : ?F <> 0 |- ?P <> 0 =>
      let HP := fresh "HP" in
      intro HP; apply H;
      first [ lra
            | match goal with
              | Hx : ?x <> 0 |- _ =>
                  apply (Rmult_eq_reg_l x); [ | exact Hx ];
                  first [ lra
                        | match goal with
                          | Hy : ?y <> 0 |- _ => apply (Rmult_eq_reg_l y); [ lra | exact Hy ]
                          end ]
              end ]
  end.

Ltac dsm_prod :=
  match goal with
  | |- 0 <= _ * _ => apply Rmult_le_pos; dsm_prod
  | |- 0 < _ * _ => apply Rmult_lt_0_compat; dsm_prod
  | |- _ => lra
  end.

Ltac dsm_pos :=
  match goal with
  | |- 0 < PI => exact PI_RGT_0
  | |- 0 < sqrt _ => apply sqrt_lt_R0; dsm_pos
  | |- 0 < Rabs _ => apply Rabs_pos_lt; dsm_nz
  | |- 0 < _ / _ => apply Rdiv_lt_0_compat; dsm_pos
  | |- 0 < / _ => apply Rinv_0_lt_compat; dsm_pos
  | |- 0 < _ * _ => apply Rmult_lt_0_compat; dsm_pos
  | |- 0 < _ ^ 2 => first [ apply pow_lt; dsm_pos | apply dsm_sq_pos; dsm_nz ]
  | |- 0 < _ ^ _ => apply pow_lt; dsm_pos
  | |- 0 < _ + _ => first [ apply Rplus_lt_le_0_compat; [dsm_pos | dsm_nonneg]
                          | apply Rplus_le_lt_0_compat; [dsm_nonneg | dsm_pos] ]
  | |- _ => first [ assumption | lra | timeout 10 nra ]
  end
with dsm_nonneg :=
  match goal with
  | |- 0 <= PI => apply Rlt_le; exact PI_RGT_0
  | |- 0 <= sqrt _ => apply sqrt_pos
  | |- 0 <= Rabs _ => apply Rabs_pos
  | |- 0 <= _ ^ 2 => apply pow2_ge_0
  | |- 0 <= _ / _ => unfold Rdiv; apply Rmult_le_pos; [dsm_nonneg | apply Rlt_le, Rinv_0_lt_compat; dsm_pos]
  | |- 0 <= _ * _ => apply Rmult_le_pos; dsm_nonneg
  | |- 0 <= _ + _ => apply Rplus_le_le_0_compat; dsm_nonneg
  | |- 0 <= _ ^ _ => apply pow_le; dsm_nonneg
  | |- 0 <= _ => apply Rlt_le; dsm_pos
  | |- _ => first [ assumption | lra | timeout 10 nra ]
  end
with dsm_nz :=
  match goal with
  | |- _ /\ _ => split; dsm_nz
  | |- PI <> 0 => exact PI_neq0
  | |- sqrt _ <> 0 => apply dsm_nz_of_pos; apply sqrt_lt_R0; dsm_pos
  | |- _ * _ <> 0 => apply Rmult_integral_contrapositive_currified; dsm_nz
  | |- _ / _ <> 0 => unfold Rdiv; apply Rmult_integral_contrapositive_currified;
                     [dsm_nz | apply Rinv_neq_0_compat; dsm_nz]
  | |- / _ <> 0 => apply Rinv_neq_0_compat; dsm_nz
  | |- _ ^ _ <> 0 => apply pow_nonzero; dsm_nz
  | |- _ <> 0 => first [ assumption | dsm_nz_ctx
                       | (apply dsm_nz_of_pos; dsm_pos) | (apply dsm_nz_of_neg; first [lra | timeout 10 nra]) ]
  end.

Ltac dsm_sgn_cases :=
  unfold dsm_sgn, Rabs in *;
  repeat match goal with
         | |- context [Rlt_dec ?a ?b] => destruct (Rlt_dec a b); cbv beta iota
         | |- context [Rcase_abs ?a] => destruct (Rcase_abs a); cbv beta iota
         end.
"""

#: Axioms a checked lemma may depend on: the ones the standard library's real numbers are built
#: on (Coq >= 8.11 constructs R classically from Cauchy/Dedekind reals).  Anything else (in
#: particular an ``Admitted`` lemma, which Coq lists as an axiom) makes the file rejected.
ALLOWED_AXIOMS = frozenset({
    "ClassicalDedekindReals.sig_forall_dec",
    "ClassicalDedekindReals.sig_not_dec",
    "FunctionalExtensionality.functional_extensionality_dep",
})
