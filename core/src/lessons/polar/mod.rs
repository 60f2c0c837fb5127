//! The polar-camera lesson: the eye on its sphere, its trail and up vector, and the twist at
//! the pole.

pub mod scene;

use crate::display::DisplayList;
use crate::state::{Animation, Info, Lesson, State};

/// The lesson (its hooks are below; the registry holds it).
pub struct PolarLesson;

/// Its `lesson=` value.
pub const NAME: &str = "polar";

const INFO: Info = Info {
    name: NAME,
    title: "Polar camera",
    summary: "Azimuth, elevation and radius, and the trouble at the pole",
    text: "The eye sits on a sphere around the center: azimuth about Y, elevation above the horizon, the radius for zoom. \
At the pole (elevation ±90°) the azimuth no longer moves the eye: it only twists the view about the line of sight. \
Two numbers cannot hold the three degrees of freedom of an orientation. \
Drag in the world view to orbit (shift-drag pans the center, the wheel zooms) and watch the eye's trail and its up vector.",
    state: "lesson=polar&model=polar&polar=40,90,5",
    // Up to the pole, where azimuth stops meaning anything.
    animation: Animation { state: "lesson=polar&model=polar&polar=40,20,5", spec: "polar.el=20..90" },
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
}
.kept();

impl Lesson for PolarLesson {
    fn info(&self) -> &'static Info {
        &INFO
    }
    fn world(&self, state: &State, list: &mut DisplayList, _caption: &mut Vec<String>) {
        list.extend(scene::polar_extras(state));
    }
    fn world_numbers(&self, state: &State) -> Vec<String> {
        scene::caption_lines(state)
    }
}
