"""Version of the model code (reported with every answer). No heavy imports."""

from model.layout import INPUTS_SHA256

# The same as pyproject.toml's version (tested). Raised whenever a change can move a number the
# service gives (integrator, model, search, limits), so an advice record names the code that
# computed it. 0.4.11: at each place where some case's margin is least (the limit, the support, in
# the motion or the hold) the case with the least margin there is confirmed as the governing case is
# (audits found a slew 1.5 % too high: a dip of the slewing drive's band lifted another support in
# the hold at another twist; and 0.64 %: another ground corner at the governing case's place);
# 0.4.10: the masses', centres of gravity's and stiffnesses' static worst ends are those of each
# grid cell's own worst set (every support that can govern is a candidate), not of the nominal
# grid's governing support, and whether a pad may reach its bearing allows for the grid's shift of
# the forces (an audit found a bearing-governed answer 8.8 % too high), and the slewing drive's band
# is sampled finer for long slew ramps and a dip's edge is looked at closer (0.86 % too high), and
# another support's set within 10 % of a cell's worst statically is a case of its own (a fast slew
# 2.9 % too high); 0.4.9: a change found worse at a case is taken by the box's other cases that keep
# the answer with less margin than it could cost them, a twin beside is tried in the values that
# came near lowering its origin's margin, is far only beyond twice the largest cost seen in the
# query, and its own twins are tried in turn, and the outriggers' stiffness is sampled in eighths
# (four answers an audit found 0.25-0.68 % too high); the step is capped just under a stability
# bound after two rejections there, and the luffing drive's fast mode is integrated exactly from 250
# 1/s (support forces within 1.1 N of an rtol 1e-10 run; 21 % fewer evaluations on the README
# example); 0.4.8: a twin beside the governing case is tried in turn in the values that lowered the
# margin where it came from, and its sibling is confirmed like the governing case (an audit found
# answers 0.25 % and 2.5 % too high), and the luffing drive's fast overdamped mode is integrated
# exactly where it relaxes faster than 450 1/s (heavy loads on short booms: support forces within 1
# N, fewer steps); 0.4.7: the damping values are confirmed like every banded value (other end and
# middle, and with the other worse values together), every value that lowered the margin is also
# tried together with the others, a governing twin is confirmed in one batch of all its values (a
# worse drive end had skipped the inside of its bands), a value a twin took inside its band has both
# ends tried (four answers an audit found 0.3-0.9 % too high), and a twin's label names a changed
# value once; 0.4.6: the boom's mass is sampled in eighths of its band too, the closer look at a
# worse value narrows in two rounds of four points, and a dip is followed to the lower answer of the
# case taken from it (an audit had found two answers 0.17 % and 0.53 % too high); 0.4.5: the
# confirmations compare whole runs' margins (a check stopped at a lift- off had ranked several
# lifting values arbitrarily) and sample the slewing drive's band in eighths of its frequency (a
# narrow dip had lifted S2 by 146 N); 0.4.4: the slewing drive's band is also sampled at its quarter
# points in the confirmation at the governing case (a dip there had left a pad 38 N over its
# bearing); 0.4.3: the boom's reach caps the answer near the smallest radius (limit "reach", was
# refused); boxes of 44 cases or more confirm the masses before the cover; and (session 14, which
# left the number unraised) the hold bound's soft pooling edge and the closer look at a value found
# worse; 0.4.2: the masses', centres of gravity's and drives' stiffness values are confirmed by
# simulation at the governing case, at both ends and the middle of each band (each worse value adds
# a case); the envelope's checks run worst first in stages; 0.4.1: a case that does not stand with
# an empty hook is answered 0 kg from its statics; the end pose of a luff along every slew angle;
# mat advice bears the empty hook too; the mass and centre-of-gravity ends (and the pads' set) are
# chosen at each ground point; damping and the slewing drive's stiffness are taken at the ends a
# simulation shows worse; 0.4.0: a load is permitted only where the crane stands with an empty hook;
# both ends of the outrigger stiffness band and, where a pad may reach its bearing, masses worst for
# the pads are envelope cases; mat advice over the whole box (docs/model.md 8.2, 8.3); 0.3.1:
# capacity around the crane simulates every point of its motion band (the estimates between samples
# were shown unsimulated) and replaces an estimate that breaks a limit by a search; max-load answers
# are unchanged; 0.3.0: a ground class given alone stands for its range (/ 2 to x 2) and the answer
# is the minimum over it (was: the class's one estimate); 0.2.1: an engine drive law with no travel
# is answered (a standing drive), no longer refused; 0.2.0: the RK4 integrator (docs/model.md 7);
# 0.1.0: everything before.
CODE_VERSION = "0.4.11"


def versions(crane_id: str, parameter_set_version: str, variant: str) -> dict[str, str]:
    """The versions block every answer carries: crane, parameter set, model and code."""
    return {
        "crane_id": crane_id,
        "parameter_set_version": parameter_set_version,
        "model_variant": variant,
        "model_inputs_sha256": INPUTS_SHA256,
        "code_version": CODE_VERSION,
    }
