//! The lessons of the lecture, registered in one place: the app's menu, the state format's
//! `lesson=` key and the snapshot tests all walk [`LESSONS`], so a lesson cannot exist
//! without its text, its URL and its goldens.
//!
//! Each text is two to four sentences that are right where the lecture is not
//! (`shared/lecture/ERRATA.md`).

use crate::state::Lesson;

/// A lesson: what the menu lists, what the panel says, and the states that show it.
#[derive(Clone, Copy, Debug)]
pub struct LessonInfo {
    pub lesson: Lesson,
    pub title: &'static str,
    /// One line for the menu.
    pub summary: &'static str,
    /// Two to four sentences for the panel.
    pub text: &'static str,
    /// The state the lesson opens with: it shows its point at once.
    pub state: &'static str,
    /// Its key states, `(name, state)`, rendered as snapshot goldens (the first is `state`).
    pub key_states: &'static [(&'static str, &'static str)],
}

/// The lessons in the lecture's order.
pub const LESSONS: [LessonInfo; 7] = [
    LessonInfo {
        lesson: Lesson::Matrices,
        title: "Camera matrices",
        summary: "Projection and view: the frustum, clip space and NDC",
        text: "The view matrix is the inverse of the camera's world transform, V = Rᵀ·T(−eye), so the two multiply to the identity. \
The projection maps the frustum to the cube [−1, 1]³ (OpenGL's depth, as in the lecture); WebGPU wants depth in [0, 1], one more matrix away. \
Move the probe p and change fov, aspect, near and far: the NDC view follows p through view space, clip space and the divide by w.",
        state: "lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8",
        key_states: &[
            ("frustum", "lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8"),
            ("probe-outside", "lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8&probe=3,0.5,4"),
            ("probe-near", "lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8&probe=-3.2,1.8,2.2"),
        ],
    },
    LessonInfo {
        lesson: Lesson::Polar,
        title: "Polar camera",
        summary: "Azimuth, elevation and radius, and the trouble at the pole",
        text: "The eye sits on a sphere around the center: azimuth about Y, elevation above the horizon, the radius for zoom. \
At the pole (elevation ±90°) the azimuth no longer moves the eye: it only twists the view about the line of sight. \
Two numbers cannot hold the three degrees of freedom of an orientation. \
Drag in the world view to orbit (shift-drag pans the center, the wheel zooms) and watch the eye's trail and its up vector.",
        state: "lesson=polar&model=polar&polar=40,90,5",
        key_states: &[
            ("pole", "lesson=polar&model=polar&polar=40,90,5"),
            ("equator", "lesson=polar&model=polar&polar=40,20,5"),
            // The azimuth turned from -140° to 40° at the pole: one eye, the up ticks fanning.
            (
                "pole-twist",
                "lesson=polar&model=polar&polar=40,90,5&trail=0.24184476264797533,-0.2418447626479753,-0.6644630243886747,-0.6644630243886746;\
0.35355339059327384,-0.3535533905932738,-0.6123724356957946,-0.6123724356957945;\
0.45451947767204376,-0.45451947767204365,-0.5416752204197018,-0.5416752204197018;\
0.5416752204197018,-0.5416752204197018,-0.45451947767204365,-0.4545194776720436;\
0.6123724356957946,-0.6123724356957945,-0.35355339059327373,-0.3535533905932737;\
0.6644630243886748,-0.6644630243886747,-0.24184476264797528,-0.24184476264797522;\
0.696364240320019,-0.6963642403200189,-0.12278780396897285,-0.12278780396897282;\
0.7071067811865476,-0.7071067811865475,0,0;\
0.696364240320019,-0.6963642403200189,0.12278780396897285,0.12278780396897282;\
0.6644630243886748,-0.6644630243886747,0.24184476264797528,0.24184476264797522",
            ),
            // The same turn at elevation 20°: the eye moves along its circle of latitude.
            (
                "orbit",
                "lesson=polar&model=polar&polar=40,20,5&trail=0.33682408883346526,-0.05939117461388472,-0.9254165783983233,-0.1631759111665348;\
0.4924038765061041,-0.08682408883346518,-0.8528685319524432,-0.15038373318043527;\
0.6330222215594891,-0.11161889704894966,-0.7544065067354889,-0.133022221559489;\
0.7544065067354889,-0.133022221559489,-0.633022221559489,-0.11161889704894963;\
0.8528685319524433,-0.1503837331804353,-0.49240387650610395,-0.08682408883346515;\
0.9254165783983234,-0.16317591116653482,-0.33682408883346515,-0.0593911746138847;\
0.9698463103929541,-0.17101007166283433,-0.17101007166283433,-0.030153689607045803;\
0.984807753012208,-0.17364817766693033,0,0;\
0.9698463103929541,-0.17101007166283433,0.17101007166283433,0.030153689607045803;\
0.9254165783983234,-0.16317591116653482,0.33682408883346515,0.0593911746138847",
            ),
        ],
    },
    LessonInfo {
        lesson: Lesson::Euler,
        title: "Euler angles and gimbal lock",
        summary: "Three rotations in a chosen order, and the lost degree of freedom",
        text: "Pitch, yaw and roll are names from a convention (the lecture pairs them with other axes); what counts is each angle's axis and the order, here Y, then X, then Z by default, each about the already rotated axes. \
When the middle rotation reaches ±90°, the first and third axes line up: the three angles control only two degrees of freedom. \
That is gimbal lock, and it happens exactly where the order predicts.",
        state: "lesson=euler&model=euler&euler=30,-90,0",
        key_states: &[
            ("lock", "lesson=euler&model=euler&euler=30,-90,0"),
            ("free", "lesson=euler&model=euler&euler=30,-45,20"),
            // Halfway through the replay: 60° about the lost axis, by quaternions.
            ("replay", "lesson=euler&model=euler&euler=30,-90,0&replay=0.5"),
        ],
    },
    LessonInfo {
        lesson: Lesson::Algebra,
        title: "Quaternion algebra",
        summary: "Length, dot, conjugate, products: why ij ≠ ji",
        text: "i, j and k are imaginary units: i² = j² = k² = ijk = −1, ij = k, jk = i, ki = j, and kj = −i (the lecture's slide says −j). \
Multiplication is non-commutative, not anti-commutative: q₁q₂ − q₂q₁ = 2(0, v₁ × v₂), so two products agree exactly when the vector parts are parallel. \
Only a unit quaternion gives a rotation matrix by the lecture's formula: normalize first.",
        // The default pair q1 = 1 + i, q2 = 1 + j, and the camera turned 120° about (−1, −1, 0),
        // where q1 in the world frame and in its own frame put it in two clearly different places.
        state: "lesson=algebra&q=0.5,-0.6123724356957945,-0.6123724356957945,0",
        key_states: &[
            ("opening", "lesson=algebra&q=0.5,-0.6123724356957945,-0.6123724356957945,0"),
            // q2 = i: parallel to the vector part of q1 = 1 + i, so the two products are one point.
            ("commuting", "lesson=algebra&q=0.5,-0.6123724356957945,-0.6123724356957945,0&q2=0,1,0,0"),
        ],
    },
    LessonInfo {
        lesson: Lesson::DoubleCover,
        title: "q and −q",
        summary: "Every orientation is two points of the hypersphere",
        text: "q and −q rotate every vector the same way, so they are the same orientation and give the same camera. \
An arc of x radians on S³ is a rotation by 2x: a full 360° turn takes q to −q, and only 720° brings it back. \
The angle between two orientations is 2·acos(|q₁·q₂|): without the absolute value q and −q would be 360° apart.",
        state: "lesson=doublecover&q=0.5,0.5,0.5,0.5",
        key_states: &[
            ("q", "lesson=doublecover&q=0.5,0.5,0.5,0.5"),
            ("minus-q", "lesson=doublecover&q=-0.5,-0.5,-0.5,-0.5"),
            ("turn-120", "lesson=doublecover&q=0.5,0.5,0.5,0.5&turn=120"),
            // A full turn of the camera: half of the great circle, q₀ to −q₀.
            ("full-turn", "lesson=doublecover&q=0.5,0.5,0.5,0.5&turn=360"),
            ("turn-540", "lesson=doublecover&q=0.5,0.5,0.5,0.5&turn=540"),
        ],
    },
    LessonInfo {
        lesson: Lesson::Arcball,
        title: "Arcball",
        summary: "Shoemake's arcball: drag to turn by twice the arc",
        text: "A drag lifts the press point p₀ and the current point p₁ onto a ball and turns by q = p₁p₀*: about p₀ × p₁, by twice the arc between them, so a drag across the whole ball is a full turn. \
It is computed from the press point, so a drag that comes back to its start restores the orientation. \
The lecture's own mapping, the screen's width and height as full turns, is the other choice under Drag. \
Drag in the world view: p₀ and p₁ stay in the URL until the next press starts a new drag from the turned camera.",
        // It opens on a drag in progress, so the arcs show at once; the next press starts anew.
        state: "lesson=arcball&q=0.9,0.1,0.3,0.1&p0=-0.45,0.25&p1=0.25,0.4",
        key_states: &[
            // A drag in progress: p₀ at the press, p₁ now; the rotation arc is twice the drag arc.
            ("drag", "lesson=arcball&q=0.9,0.1,0.3,0.1&p0=-0.45,0.25&p1=0.25,0.4"),
            // Constrained to the body's Y axis: both points go onto the great circle around it.
            ("constrained", "lesson=arcball&q=0.9,0.1,0.3,0.1&axis=body-y&p0=-0.45,0.25&p1=0.25,0.4"),
            // The lecture's mapping, the same drag: the square's sides are full turns.
            ("screen", "lesson=arcball&q=0.9,0.1,0.3,0.1&arcball=screen&p0=-0.45,0.25&p1=0.25,0.4"),
        ],
    },
    LessonInfo {
        lesson: Lesson::Slerp,
        title: "Interpolation",
        summary: "slerp, nlerp and the naive lerp between two orientations",
        text: "slerp(t) = sin((1−t)θ)/sin θ · q₁ + sin(tθ)/sin θ · q₂, with cos θ = q₁·q₂ (q₂ negated first when that is negative, to go the short way), moves along the great arc at constant speed. \
The naive (1−t)q₁ + tq₂ cuts the chord: its norm dips below 1 and its speed is not constant. \
nlerp normalizes it back onto the sphere, but its speed still varies.",
        // Keys of 2·acos(−0.6) ≈ 254° about Y and about X (exact decimals): on the picture the arc runs outside the unit sphere
        // and the chord well inside it.
        state: "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.5",
        key_states: &[
            ("midpoint", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.5"),
            ("quarter", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.25&interp=nlerp"),
            ("long-way", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.25&way=long"),
            ("nearly-equal", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.000001,0.8,0&t=0.5"),
            ("nearly-opposite", "lesson=slerp&a=-0.6,0,0.8,0&b=0.6,0.000001,-0.8,0&t=0.5&interp=lerp"),
        ],
    },
];

/// The registry entry of a lesson.
#[must_use]
pub fn info(lesson: Lesson) -> &'static LessonInfo {
    &LESSONS[lesson as usize]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::State;

    #[test]
    fn the_registry_is_in_the_lectures_order_and_complete() {
        assert_eq!(LESSONS.map(|l| l.lesson), Lesson::ALL);
        for l in Lesson::ALL {
            assert_eq!(info(l).lesson, l);
        }
    }

    #[test]
    fn every_lesson_state_parses_cleanly_and_names_its_lesson() {
        for l in &LESSONS {
            assert_eq!(l.key_states[0].1, l.state, "{}: the first key state is the opening state", l.title);
            for (name, s) in l.key_states {
                let p = State::parse(s).unwrap_or_else(|e| panic!("{} {name}: {e}", l.title));
                assert!(p.warnings.is_empty(), "{} {name}: {:?}", l.title, p.warnings);
                assert_eq!(p.state.lesson, Some(l.lesson), "{} {name}", l.title);
            }
        }
    }

    #[test]
    fn each_lesson_opens_in_the_model_its_panel_drives() {
        let open = |l: Lesson| State::parse(info(l).state).unwrap().state;
        assert!(open(Lesson::Slerp).interp.is_some(), "the slerp panel's keys come from its opening state");
        assert!(matches!(open(Lesson::Euler).rotation, crate::state::Rotation::Euler { .. }));
        assert!(matches!(open(Lesson::Polar).rotation, crate::state::Rotation::Polar { .. }));
        assert!(matches!(open(Lesson::DoubleCover).rotation, crate::state::Rotation::Quat(_)));
        assert!(open(Lesson::Arcball).ball_drag.is_some(), "the arcball lesson opens on a drag");
    }

    #[test]
    fn texts_have_two_to_four_sentences() {
        for l in &LESSONS {
            let sentences = l.text.matches(". ").count() + 1;
            assert!((2..=4).contains(&sentences), "{}: {sentences} sentences", l.title);
            assert!(l.summary.len() < 80, "{}: the menu line is too long", l.title);
        }
    }

    #[test]
    fn the_texts_say_what_the_errata_say() {
        assert!(info(Lesson::Algebra).text.contains("kj = −i"));
        assert!(info(Lesson::Algebra).text.contains("non-commutative"));
        assert!(info(Lesson::DoubleCover).text.contains("|q₁·q₂|"));
        assert!(info(Lesson::Arcball).text.contains("twice the arc"));
    }
}
