//! Names typed with letters of another script that look like Latin ones: a Cyrillic `а`
//! (U+0430) in `theta_dot` and in the coordinate an input drives.
model lookalikes;
coord theta: "rad";
param m: "kg";
input tau: "N m" -> thetа;
kinetic = 1/2*m*thetа_dot^2;
