//! Road heights at several runs' stage times at once (SIMD lanes): the bumps' cosine in every
//! lane together, each lane's value the lone road's bit for bit; other roads lane by lane.

use super::bumps::{bump_height, bump_phase};
use super::cosine::cos_turns_lanes;
use super::{Road, RoadInput};
use crate::ode::Lane;

/// The heights of each lane's road (none: 0) at its six stage times `times[s][lane]`, into
/// `out`.
#[inline(always)]
pub(crate) fn lane_heights<const L: usize>(
    roads: &[Option<&RoadInput>; L],
    times: &[Lane<L>; 6],
    out: &mut [Lane<L>; 6],
) {
    // A lane on a bump: its height, start and duration; on the flat, height 0 (selected below).
    let (mut height, mut start, mut duration) = ([0.0; L], [0.0; L], [1.0; L]);
    let mut on = [false; L];
    let mut cosine = [false; L];
    for (lane, road) in roads.iter().enumerate() {
        let ts: [f64; 6] = std::array::from_fn(|s| times[s].at(lane));
        // A step never crosses a bump's ends (they are breakpoints): one piece holds all.
        let piece = match road {
            Some(RoadInput::Bumps(b)) => b.bump_under(&ts),
            _ => None,
        };
        match (road, piece) {
            (_, Some(under)) => {
                cosine[lane] = true;
                if let Some(bump) = under {
                    (height[lane], start[lane], duration[lane]) =
                        (bump.height, bump.start, bump.duration);
                    on[lane] = true;
                }
            }
            (Some(r), None) => {
                let mut hs = [0.0; 6];
                r.heights(&ts, &mut hs);
                for s in 0..6 {
                    out[s].0[lane] = hs[s];
                }
            }
            (None, None) => {
                for o in out.iter_mut() {
                    o.0[lane] = 0.0;
                }
            }
        }
    }
    if !cosine.contains(&true) {
        return;
    }
    let (height, start, duration) = (Lane(height), Lane(start), Lane(duration));
    for s in 0..6 {
        let v = bump_height(
            height,
            cos_turns_lanes(bump_phase(start, duration, times[s])),
        );
        for lane in 0..L {
            if cosine[lane] {
                out[s].0[lane] = if on[lane] { v.0[lane] } else { 0.0 };
            }
        }
    }
}
