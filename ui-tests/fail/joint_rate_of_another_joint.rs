// A joint's rate is named by the joint's two frames: the waist's rate does
// not drive the shoulder.
use hassenpflug::kinematics::{Joint, JointRate};
use hassenpflug::{Column, Pose};

hassenpflug::frame! {
    pub Base = "b";
    pub Link1 = "1";
    pub Link2 = "2";
}

fn main() {
    let shoulder = Joint::try_revolute(Pose::<Link1, Link2>::identity(), Column::e2()).unwrap();
    let waist_rate = JointRate::<Base, Link1>::new(0.5);
    let _ = shoulder.twist(waist_rate);
}
