/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) general_3link_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_sq CASADI_PREFIX(sq)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void general_3link_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int general_3link_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int general_3link_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {3, 1, 1};
static const casadi_int casadi_s1[3] = {3, 3, 1};

/* general_3link_mass_matrix:(q[3])->(m[3x3]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=1.2822241735939932e+00;
  a01=3.4636531035908141e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=cos(a02);
  a04=arg[0]? arg[0][1] : 0;
  a04=(a02+a04);
  a05=arg[0]? arg[0][2] : 0;
  a05=(a04+a05);
  a06=cos(a05);
  a07=(a03*a06);
  a08=(a01*a07);
  a00=(a00+a08);
  a02=sin(a02);
  a05=sin(a05);
  a08=(a02*a05);
  a01=(a01*a08);
  a00=(a00+a01);
  a01=4.0838548358213761e-01;
  a09=cos(a04);
  a06=(a09*a06);
  a10=(a01*a06);
  a00=(a00+a10);
  a04=sin(a04);
  a05=(a04*a05);
  a01=(a01*a05);
  a00=(a00+a01);
  a11=9.8366290700083714e-01;
  a03=(a03*a09);
  a09=(a11*a03);
  a00=(a00+a09);
  a02=(a02*a04);
  a11=(a11*a02);
  a00=(a00+a11);
  if (res[0]!=0) res[0][0]=a00;
  a00=1.7318265517954071e-01;
  a07=(a00*a07);
  a00=(a00*a08);
  a07=(a07+a00);
  a00=6.5892912098196654e-01;
  a08=(a07+a00);
  a08=(a08+a10);
  a08=(a08+a01);
  a11=4.9183145350041857e-01;
  a03=(a11*a03);
  a08=(a08+a03);
  a11=(a11*a02);
  a08=(a08+a11);
  if (res[0]!=0) res[0][1]=a08;
  a11=2.0419274179106880e-01;
  a06=(a11*a06);
  a07=(a07+a06);
  a11=(a11*a05);
  a07=(a07+a11);
  a05=1.3931614154363281e-01;
  a07=(a07+a05);
  if (res[0]!=0) res[0][2]=a07;
  if (res[0]!=0) res[0][3]=a08;
  a00=(a00+a10);
  a00=(a00+a01);
  if (res[0]!=0) res[0][4]=a00;
  a06=(a06+a11);
  a06=(a06+a05);
  if (res[0]!=0) res[0][5]=a06;
  if (res[0]!=0) res[0][6]=a07;
  if (res[0]!=0) res[0][7]=a06;
  if (res[0]!=0) res[0][8]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_mass_matrix(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_3link_mass_matrix_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_3link_mass_matrix_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_3link_mass_matrix_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_3link_mass_matrix_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_3link_mass_matrix_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int general_3link_mass_matrix_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_3link_mass_matrix_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_mass_matrix_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_mass_matrix_name_out(casadi_int i) {
  switch (i) {
    case 0: return "m";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_mass_matrix_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_mass_matrix_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_3link_mass_matrix_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_mass_matrix_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_3link_coriolis_vector:(q[3],qd[3])->(cqd[3]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
  a00=arg[1]? arg[1][0] : 0;
  a01=3.4636531035908141e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=arg[0]? arg[0][1] : 0;
  a03=(a02+a03);
  a04=arg[0]? arg[0][2] : 0;
  a04=(a03+a04);
  a05=sin(a04);
  a06=cos(a02);
  a07=(a06*a00);
  a08=(a05*a07);
  a02=sin(a02);
  a04=cos(a04);
  a09=arg[1]? arg[1][1] : 0;
  a10=(a00+a09);
  a11=arg[1]? arg[1][2] : 0;
  a12=(a10+a11);
  a13=(a04*a12);
  a14=(a02*a13);
  a08=(a08+a14);
  a14=(a01*a08);
  a15=(a02*a00);
  a16=(a04*a15);
  a17=(a05*a12);
  a18=(a06*a17);
  a16=(a16+a18);
  a01=(a01*a16);
  a14=(a14-a01);
  a01=4.0838548358213761e-01;
  a18=sin(a03);
  a19=(a18*a10);
  a20=(a04*a19);
  a03=cos(a03);
  a17=(a03*a17);
  a20=(a20+a17);
  a17=(a01*a20);
  a14=(a14-a17);
  a21=(a03*a10);
  a22=(a05*a21);
  a13=(a18*a13);
  a22=(a22+a13);
  a01=(a01*a22);
  a14=(a14+a01);
  a13=9.8366290700083714e-01;
  a15=(a03*a15);
  a19=(a06*a19);
  a15=(a15+a19);
  a19=(a13*a15);
  a14=(a14-a19);
  a07=(a18*a07);
  a21=(a02*a21);
  a07=(a07+a21);
  a13=(a13*a07);
  a14=(a14+a13);
  a14=(a00*a14);
  a13=1.7318265517954071e-01;
  a08=(a13*a08);
  a16=(a13*a16);
  a08=(a08-a16);
  a16=(a08-a17);
  a16=(a16+a01);
  a21=4.9183145350041857e-01;
  a15=(a21*a15);
  a16=(a16-a15);
  a07=(a21*a07);
  a16=(a16+a07);
  a07=(a09*a16);
  a14=(a14+a07);
  a07=2.0419274179106880e-01;
  a20=(a07*a20);
  a08=(a08-a20);
  a22=(a07*a22);
  a08=(a08+a22);
  a15=(a11*a08);
  a14=(a14+a15);
  a15=(a00*a12);
  a13=(a13*a15);
  a15=(a05*a13);
  a19=(a00*a10);
  a21=(a21*a19);
  a19=(a18*a21);
  a15=(a15+a19);
  a15=(a06*a15);
  a10=(a10*a12);
  a07=(a07*a10);
  a10=(a18*a07);
  a12=(a02*a13);
  a10=(a10+a12);
  a10=(a04*a10);
  a12=(a03*a07);
  a19=(a06*a13);
  a12=(a12+a19);
  a12=(a05*a12);
  a10=(a10-a12);
  a05=(a05*a07);
  a12=(a02*a21);
  a05=(a05+a12);
  a05=(a03*a05);
  a05=(a10+a05);
  a07=(a04*a07);
  a06=(a06*a21);
  a07=(a07+a06);
  a18=(a18*a07);
  a05=(a05-a18);
  a15=(a15+a05);
  a04=(a04*a13);
  a03=(a03*a21);
  a04=(a04+a03);
  a02=(a02*a04);
  a15=(a15-a02);
  a14=(a14-a15);
  if (res[0]!=0) res[0][0]=a14;
  a16=(a00*a16);
  a01=(a01-a17);
  a01=(a09*a01);
  a16=(a16+a01);
  a22=(a22-a20);
  a11=(a11*a22);
  a16=(a16+a11);
  a16=(a16-a05);
  if (res[0]!=0) res[0][1]=a16;
  a00=(a00*a08);
  a09=(a09*a22);
  a00=(a00+a09);
  a00=(a00-a10);
  if (res[0]!=0) res[0][2]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_coriolis_vector(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_3link_coriolis_vector_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_3link_coriolis_vector_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_3link_coriolis_vector_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_3link_coriolis_vector_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_3link_coriolis_vector_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int general_3link_coriolis_vector_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_3link_coriolis_vector_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_coriolis_vector_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_coriolis_vector_name_out(casadi_int i) {
  switch (i) {
    case 0: return "cqd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_coriolis_vector_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_coriolis_vector_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_3link_coriolis_vector_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_coriolis_vector_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_3link_gravity:(q[3])->(g[3]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3;
  a0=4.7052041509415821e+00;
  a1=arg[0]? arg[0][0] : 0;
  a2=arg[0]? arg[0][1] : 0;
  a2=(a1+a2);
  a3=arg[0]? arg[0][2] : 0;
  a3=(a2+a3);
  a3=sin(a3);
  a0=(a0*a3);
  a3=1.3362581802286575e+01;
  a2=sin(a2);
  a3=(a3*a2);
  a3=(a0+a3);
  a2=1.7967561283311078e+01;
  a1=sin(a1);
  a2=(a2*a1);
  a2=(a3+a2);
  a2=(-a2);
  if (res[0]!=0) res[0][0]=a2;
  a3=(-a3);
  if (res[0]!=0) res[0][1]=a3;
  a0=(-a0);
  if (res[0]!=0) res[0][2]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_gravity(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_3link_gravity_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_3link_gravity_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_3link_gravity_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_3link_gravity_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_3link_gravity_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int general_3link_gravity_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_3link_gravity_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_gravity_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_gravity_name_out(casadi_int i) {
  switch (i) {
    case 0: return "g";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_gravity_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_gravity_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_3link_gravity_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_gravity_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_3link_inverse_dynamics:(q[3],qd[3],qdd[3])->(tau[3]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38;
  a00=1.2822241735939932e+00;
  a01=3.4636531035908141e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=cos(a02);
  a04=arg[0]? arg[0][1] : 0;
  a04=(a02+a04);
  a05=arg[0]? arg[0][2] : 0;
  a05=(a04+a05);
  a06=cos(a05);
  a07=(a03*a06);
  a08=(a01*a07);
  a00=(a00+a08);
  a02=sin(a02);
  a05=sin(a05);
  a08=(a02*a05);
  a09=(a01*a08);
  a00=(a00+a09);
  a09=4.0838548358213761e-01;
  a10=cos(a04);
  a11=(a10*a06);
  a12=(a09*a11);
  a00=(a00+a12);
  a04=sin(a04);
  a13=(a04*a05);
  a14=(a09*a13);
  a00=(a00+a14);
  a15=9.8366290700083714e-01;
  a16=(a03*a10);
  a17=(a15*a16);
  a00=(a00+a17);
  a17=(a02*a04);
  a18=(a15*a17);
  a00=(a00+a18);
  a18=arg[2]? arg[2][0] : 0;
  a00=(a00*a18);
  a19=1.7318265517954071e-01;
  a07=(a19*a07);
  a08=(a19*a08);
  a07=(a07+a08);
  a08=6.5892912098196654e-01;
  a20=(a07+a08);
  a20=(a20+a12);
  a20=(a20+a14);
  a21=4.9183145350041857e-01;
  a16=(a21*a16);
  a20=(a20+a16);
  a17=(a21*a17);
  a20=(a20+a17);
  a17=arg[2]? arg[2][1] : 0;
  a16=(a20*a17);
  a00=(a00+a16);
  a16=2.0419274179106880e-01;
  a11=(a16*a11);
  a07=(a07+a11);
  a13=(a16*a13);
  a07=(a07+a13);
  a22=1.3931614154363281e-01;
  a07=(a07+a22);
  a23=arg[2]? arg[2][2] : 0;
  a24=(a07*a23);
  a00=(a00+a24);
  a24=arg[1]? arg[1][0] : 0;
  a25=(a03*a24);
  a26=(a05*a25);
  a27=arg[1]? arg[1][1] : 0;
  a28=(a24+a27);
  a29=arg[1]? arg[1][2] : 0;
  a30=(a28+a29);
  a31=(a06*a30);
  a32=(a02*a31);
  a26=(a26+a32);
  a32=(a01*a26);
  a33=(a02*a24);
  a34=(a06*a33);
  a35=(a05*a30);
  a36=(a03*a35);
  a34=(a34+a36);
  a01=(a01*a34);
  a32=(a32-a01);
  a01=(a04*a28);
  a36=(a06*a01);
  a35=(a10*a35);
  a36=(a36+a35);
  a35=(a09*a36);
  a32=(a32-a35);
  a37=(a10*a28);
  a38=(a05*a37);
  a31=(a04*a31);
  a38=(a38+a31);
  a09=(a09*a38);
  a32=(a32+a09);
  a33=(a10*a33);
  a01=(a03*a01);
  a33=(a33+a01);
  a01=(a15*a33);
  a32=(a32-a01);
  a25=(a04*a25);
  a37=(a02*a37);
  a25=(a25+a37);
  a15=(a15*a25);
  a32=(a32+a15);
  a32=(a24*a32);
  a26=(a19*a26);
  a34=(a19*a34);
  a26=(a26-a34);
  a34=(a26-a35);
  a34=(a34+a09);
  a33=(a21*a33);
  a34=(a34-a33);
  a25=(a21*a25);
  a34=(a34+a25);
  a25=(a27*a34);
  a32=(a32+a25);
  a36=(a16*a36);
  a26=(a26-a36);
  a38=(a16*a38);
  a26=(a26+a38);
  a25=(a29*a26);
  a32=(a32+a25);
  a25=(a24*a30);
  a19=(a19*a25);
  a25=(a05*a19);
  a33=(a24*a28);
  a21=(a21*a33);
  a33=(a04*a21);
  a25=(a25+a33);
  a25=(a03*a25);
  a28=(a28*a30);
  a16=(a16*a28);
  a28=(a04*a16);
  a30=(a02*a19);
  a28=(a28+a30);
  a28=(a06*a28);
  a30=(a10*a16);
  a33=(a03*a19);
  a30=(a30+a33);
  a30=(a05*a30);
  a28=(a28-a30);
  a30=(a05*a16);
  a33=(a02*a21);
  a30=(a30+a33);
  a30=(a10*a30);
  a30=(a28+a30);
  a16=(a06*a16);
  a03=(a03*a21);
  a16=(a16+a03);
  a16=(a04*a16);
  a30=(a30-a16);
  a25=(a25+a30);
  a06=(a06*a19);
  a10=(a10*a21);
  a06=(a06+a10);
  a06=(a02*a06);
  a25=(a25-a06);
  a32=(a32-a25);
  a00=(a00+a32);
  a32=4.7052041509415821e+00;
  a32=(a32*a05);
  a05=1.3362581802286575e+01;
  a05=(a05*a04);
  a05=(a32+a05);
  a04=1.7967561283311078e+01;
  a04=(a04*a02);
  a04=(a05+a04);
  a00=(a00-a04);
  if (res[0]!=0) res[0][0]=a00;
  a20=(a20*a18);
  a08=(a08+a12);
  a08=(a08+a14);
  a08=(a08*a17);
  a20=(a20+a08);
  a11=(a11+a13);
  a11=(a11+a22);
  a13=(a11*a23);
  a20=(a20+a13);
  a34=(a24*a34);
  a09=(a09-a35);
  a09=(a27*a09);
  a34=(a34+a09);
  a38=(a38-a36);
  a29=(a29*a38);
  a34=(a34+a29);
  a34=(a34-a30);
  a20=(a20+a34);
  a20=(a20-a05);
  if (res[0]!=0) res[0][1]=a20;
  a07=(a07*a18);
  a11=(a11*a17);
  a07=(a07+a11);
  a22=(a22*a23);
  a07=(a07+a22);
  a24=(a24*a26);
  a27=(a27*a38);
  a24=(a24+a27);
  a24=(a24-a28);
  a07=(a07+a24);
  a07=(a07-a32);
  if (res[0]!=0) res[0][2]=a07;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_inverse_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_3link_inverse_dynamics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_3link_inverse_dynamics_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_3link_inverse_dynamics_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_3link_inverse_dynamics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_3link_inverse_dynamics_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int general_3link_inverse_dynamics_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_3link_inverse_dynamics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_inverse_dynamics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "qdd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_inverse_dynamics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_inverse_dynamics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_inverse_dynamics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_3link_inverse_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_inverse_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_3link_forward_dynamics:(q[3],qd[3],tau[3])->(qdd[3]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29;
  a00=arg[2]? arg[2][0] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=3.4636531035908141e-01;
  a03=arg[0]? arg[0][0] : 0;
  a04=arg[0]? arg[0][1] : 0;
  a04=(a03+a04);
  a05=arg[0]? arg[0][2] : 0;
  a05=(a04+a05);
  a06=sin(a05);
  a07=cos(a03);
  a08=(a07*a01);
  a09=(a06*a08);
  a03=sin(a03);
  a05=cos(a05);
  a10=arg[1]? arg[1][1] : 0;
  a11=(a01+a10);
  a12=arg[1]? arg[1][2] : 0;
  a13=(a11+a12);
  a14=(a05*a13);
  a15=(a03*a14);
  a09=(a09+a15);
  a15=(a02*a09);
  a16=(a03*a01);
  a17=(a05*a16);
  a18=(a06*a13);
  a19=(a07*a18);
  a17=(a17+a19);
  a19=(a02*a17);
  a15=(a15-a19);
  a19=4.0838548358213761e-01;
  a20=sin(a04);
  a21=(a20*a11);
  a22=(a05*a21);
  a04=cos(a04);
  a18=(a04*a18);
  a22=(a22+a18);
  a18=(a19*a22);
  a15=(a15-a18);
  a23=(a04*a11);
  a24=(a06*a23);
  a14=(a20*a14);
  a24=(a24+a14);
  a14=(a19*a24);
  a15=(a15+a14);
  a25=9.8366290700083714e-01;
  a16=(a04*a16);
  a21=(a07*a21);
  a16=(a16+a21);
  a21=(a25*a16);
  a15=(a15-a21);
  a08=(a20*a08);
  a23=(a03*a23);
  a08=(a08+a23);
  a23=(a25*a08);
  a15=(a15+a23);
  a15=(a01*a15);
  a23=1.7318265517954071e-01;
  a09=(a23*a09);
  a17=(a23*a17);
  a09=(a09-a17);
  a17=(a09-a18);
  a17=(a17+a14);
  a21=4.9183145350041857e-01;
  a16=(a21*a16);
  a17=(a17-a16);
  a08=(a21*a08);
  a17=(a17+a08);
  a08=(a10*a17);
  a15=(a15+a08);
  a08=2.0419274179106880e-01;
  a22=(a08*a22);
  a09=(a09-a22);
  a24=(a08*a24);
  a09=(a09+a24);
  a16=(a12*a09);
  a15=(a15+a16);
  a16=(a01*a13);
  a16=(a23*a16);
  a26=(a06*a16);
  a27=(a01*a11);
  a27=(a21*a27);
  a28=(a20*a27);
  a26=(a26+a28);
  a26=(a07*a26);
  a11=(a11*a13);
  a11=(a08*a11);
  a13=(a20*a11);
  a28=(a03*a16);
  a13=(a13+a28);
  a13=(a05*a13);
  a28=(a04*a11);
  a29=(a07*a16);
  a28=(a28+a29);
  a28=(a06*a28);
  a13=(a13-a28);
  a28=(a06*a11);
  a29=(a03*a27);
  a28=(a28+a29);
  a28=(a04*a28);
  a28=(a13+a28);
  a11=(a05*a11);
  a29=(a07*a27);
  a11=(a11+a29);
  a11=(a20*a11);
  a28=(a28-a11);
  a26=(a26+a28);
  a16=(a05*a16);
  a27=(a04*a27);
  a16=(a16+a27);
  a16=(a03*a16);
  a26=(a26-a16);
  a15=(a15-a26);
  a00=(a00-a15);
  a15=4.7052041509415821e+00;
  a15=(a15*a06);
  a26=1.3362581802286575e+01;
  a26=(a26*a20);
  a26=(a15+a26);
  a16=1.7967561283311078e+01;
  a16=(a16*a03);
  a16=(a26+a16);
  a00=(a00+a16);
  a16=1.2822241735939932e+00;
  a27=(a07*a05);
  a11=(a02*a27);
  a16=(a16+a11);
  a11=(a03*a06);
  a02=(a02*a11);
  a16=(a16+a02);
  a05=(a04*a05);
  a02=(a19*a05);
  a16=(a16+a02);
  a06=(a20*a06);
  a19=(a19*a06);
  a16=(a16+a19);
  a07=(a07*a04);
  a04=(a25*a07);
  a16=(a16+a04);
  a03=(a03*a20);
  a25=(a25*a03);
  a16=(a16+a25);
  a25=(a00/a16);
  a27=(a23*a27);
  a23=(a23*a11);
  a27=(a27+a23);
  a23=6.5892912098196654e-01;
  a11=(a27+a23);
  a11=(a11+a02);
  a11=(a11+a19);
  a07=(a21*a07);
  a11=(a11+a07);
  a21=(a21*a03);
  a11=(a11+a21);
  a11=(a11/a16);
  a21=arg[2]? arg[2][1] : 0;
  a17=(a01*a17);
  a14=(a14-a18);
  a14=(a10*a14);
  a17=(a17+a14);
  a24=(a24-a22);
  a12=(a12*a24);
  a17=(a17+a12);
  a17=(a17-a28);
  a21=(a21-a17);
  a21=(a21+a26);
  a26=(a11*a00);
  a21=(a21-a26);
  a23=(a23+a02);
  a23=(a23+a19);
  a19=casadi_sq(a11);
  a19=(a19*a16);
  a23=(a23-a19);
  a19=(a21/a23);
  a05=(a08*a05);
  a08=(a08*a06);
  a06=(a05+a08);
  a02=1.3931614154363281e-01;
  a06=(a06+a02);
  a27=(a27+a05);
  a27=(a27+a08);
  a27=(a27+a02);
  a27=(a27/a16);
  a08=(a27*a11);
  a08=(a08*a16);
  a06=(a06-a08);
  a06=(a06/a23);
  a08=arg[2]? arg[2][2] : 0;
  a01=(a01*a09);
  a10=(a10*a24);
  a01=(a01+a10);
  a01=(a01-a13);
  a08=(a08-a01);
  a08=(a08+a15);
  a00=(a27*a00);
  a08=(a08-a00);
  a21=(a06*a21);
  a08=(a08-a21);
  a21=casadi_sq(a27);
  a21=(a21*a16);
  a02=(a02-a21);
  a21=casadi_sq(a06);
  a21=(a21*a23);
  a02=(a02-a21);
  a08=(a08/a02);
  a06=(a06*a08);
  a19=(a19-a06);
  a11=(a11*a19);
  a25=(a25-a11);
  a27=(a27*a08);
  a25=(a25-a27);
  if (res[0]!=0) res[0][0]=a25;
  if (res[0]!=0) res[0][1]=a19;
  if (res[0]!=0) res[0][2]=a08;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_forward_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_3link_forward_dynamics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_3link_forward_dynamics_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_3link_forward_dynamics_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_3link_forward_dynamics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_3link_forward_dynamics_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int general_3link_forward_dynamics_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_3link_forward_dynamics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_forward_dynamics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_forward_dynamics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "qdd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_forward_dynamics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_forward_dynamics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_3link_forward_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_forward_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_3link_computed_torque:(q[3],qd[3],q_ref[3],qd_ref[3],qdd_ref[3])->(tau[3]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38;
  a00=1.2822241735939932e+00;
  a01=3.4636531035908141e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=cos(a02);
  a04=arg[0]? arg[0][1] : 0;
  a05=(a02+a04);
  a06=arg[0]? arg[0][2] : 0;
  a07=(a05+a06);
  a08=cos(a07);
  a09=(a03*a08);
  a10=(a01*a09);
  a00=(a00+a10);
  a10=sin(a02);
  a07=sin(a07);
  a11=(a10*a07);
  a12=(a01*a11);
  a00=(a00+a12);
  a12=4.0838548358213761e-01;
  a13=cos(a05);
  a14=(a13*a08);
  a15=(a12*a14);
  a00=(a00+a15);
  a05=sin(a05);
  a16=(a05*a07);
  a17=(a12*a16);
  a00=(a00+a17);
  a18=9.8366290700083714e-01;
  a19=(a03*a13);
  a20=(a18*a19);
  a00=(a00+a20);
  a20=(a10*a05);
  a21=(a18*a20);
  a00=(a00+a21);
  a21=arg[4]? arg[4][0] : 0;
  a22=20.;
  a23=arg[3]? arg[3][0] : 0;
  a24=arg[1]? arg[1][0] : 0;
  a23=(a23-a24);
  a23=(a22*a23);
  a21=(a21+a23);
  a23=100.;
  a25=arg[2]? arg[2][0] : 0;
  a25=(a25-a02);
  a25=(a23*a25);
  a21=(a21+a25);
  a00=(a00*a21);
  a25=1.7318265517954071e-01;
  a09=(a25*a09);
  a11=(a25*a11);
  a09=(a09+a11);
  a11=6.5892912098196654e-01;
  a02=(a09+a11);
  a02=(a02+a15);
  a02=(a02+a17);
  a26=4.9183145350041857e-01;
  a19=(a26*a19);
  a02=(a02+a19);
  a20=(a26*a20);
  a02=(a02+a20);
  a20=arg[4]? arg[4][1] : 0;
  a19=arg[3]? arg[3][1] : 0;
  a27=arg[1]? arg[1][1] : 0;
  a19=(a19-a27);
  a19=(a22*a19);
  a20=(a20+a19);
  a19=arg[2]? arg[2][1] : 0;
  a19=(a19-a04);
  a19=(a23*a19);
  a20=(a20+a19);
  a19=(a02*a20);
  a00=(a00+a19);
  a19=2.0419274179106880e-01;
  a14=(a19*a14);
  a09=(a09+a14);
  a16=(a19*a16);
  a09=(a09+a16);
  a04=1.3931614154363281e-01;
  a09=(a09+a04);
  a28=arg[4]? arg[4][2] : 0;
  a29=arg[3]? arg[3][2] : 0;
  a30=arg[1]? arg[1][2] : 0;
  a29=(a29-a30);
  a22=(a22*a29);
  a28=(a28+a22);
  a22=arg[2]? arg[2][2] : 0;
  a22=(a22-a06);
  a23=(a23*a22);
  a28=(a28+a23);
  a23=(a09*a28);
  a00=(a00+a23);
  a23=(a03*a24);
  a22=(a07*a23);
  a06=(a24+a27);
  a29=(a06+a30);
  a31=(a08*a29);
  a32=(a10*a31);
  a22=(a22+a32);
  a32=(a01*a22);
  a33=(a10*a24);
  a34=(a08*a33);
  a35=(a07*a29);
  a36=(a03*a35);
  a34=(a34+a36);
  a01=(a01*a34);
  a32=(a32-a01);
  a01=(a05*a06);
  a36=(a08*a01);
  a35=(a13*a35);
  a36=(a36+a35);
  a35=(a12*a36);
  a32=(a32-a35);
  a37=(a13*a06);
  a38=(a07*a37);
  a31=(a05*a31);
  a38=(a38+a31);
  a12=(a12*a38);
  a32=(a32+a12);
  a33=(a13*a33);
  a01=(a03*a01);
  a33=(a33+a01);
  a01=(a18*a33);
  a32=(a32-a01);
  a23=(a05*a23);
  a37=(a10*a37);
  a23=(a23+a37);
  a18=(a18*a23);
  a32=(a32+a18);
  a32=(a24*a32);
  a22=(a25*a22);
  a34=(a25*a34);
  a22=(a22-a34);
  a34=(a22-a35);
  a34=(a34+a12);
  a33=(a26*a33);
  a34=(a34-a33);
  a23=(a26*a23);
  a34=(a34+a23);
  a23=(a27*a34);
  a32=(a32+a23);
  a36=(a19*a36);
  a22=(a22-a36);
  a38=(a19*a38);
  a22=(a22+a38);
  a23=(a30*a22);
  a32=(a32+a23);
  a23=(a24*a29);
  a25=(a25*a23);
  a23=(a07*a25);
  a33=(a24*a06);
  a26=(a26*a33);
  a33=(a05*a26);
  a23=(a23+a33);
  a23=(a03*a23);
  a06=(a06*a29);
  a19=(a19*a06);
  a06=(a05*a19);
  a29=(a10*a25);
  a06=(a06+a29);
  a06=(a08*a06);
  a29=(a13*a19);
  a33=(a03*a25);
  a29=(a29+a33);
  a29=(a07*a29);
  a06=(a06-a29);
  a29=(a07*a19);
  a33=(a10*a26);
  a29=(a29+a33);
  a29=(a13*a29);
  a29=(a06+a29);
  a19=(a08*a19);
  a03=(a03*a26);
  a19=(a19+a03);
  a19=(a05*a19);
  a29=(a29-a19);
  a23=(a23+a29);
  a08=(a08*a25);
  a13=(a13*a26);
  a08=(a08+a13);
  a08=(a10*a08);
  a23=(a23-a08);
  a32=(a32-a23);
  a00=(a00+a32);
  a32=4.7052041509415821e+00;
  a32=(a32*a07);
  a07=1.3362581802286575e+01;
  a07=(a07*a05);
  a07=(a32+a07);
  a05=1.7967561283311078e+01;
  a05=(a05*a10);
  a05=(a07+a05);
  a00=(a00-a05);
  if (res[0]!=0) res[0][0]=a00;
  a02=(a02*a21);
  a11=(a11+a15);
  a11=(a11+a17);
  a11=(a11*a20);
  a02=(a02+a11);
  a14=(a14+a16);
  a14=(a14+a04);
  a16=(a14*a28);
  a02=(a02+a16);
  a34=(a24*a34);
  a12=(a12-a35);
  a12=(a27*a12);
  a34=(a34+a12);
  a38=(a38-a36);
  a30=(a30*a38);
  a34=(a34+a30);
  a34=(a34-a29);
  a02=(a02+a34);
  a02=(a02-a07);
  if (res[0]!=0) res[0][1]=a02;
  a09=(a09*a21);
  a14=(a14*a20);
  a09=(a09+a14);
  a04=(a04*a28);
  a09=(a09+a04);
  a24=(a24*a22);
  a27=(a27*a38);
  a24=(a24+a27);
  a24=(a24-a06);
  a09=(a09+a24);
  a09=(a09-a32);
  if (res[0]!=0) res[0][2]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_computed_torque(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_3link_computed_torque_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_3link_computed_torque_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_3link_computed_torque_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_3link_computed_torque_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_3link_computed_torque_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int general_3link_computed_torque_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_3link_computed_torque_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_computed_torque_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "q_ref";
    case 3: return "qd_ref";
    case 4: return "qdd_ref";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_computed_torque_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_computed_torque_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_computed_torque_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_3link_computed_torque_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_computed_torque_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_3link_hinf_torque:(q[3],qd[3],q_ref[3],qd_ref[3],qdd_ref[3])->(tau[3]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45;
  a00=1.2822241735939932e+00;
  a01=3.4636531035908141e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=cos(a02);
  a04=arg[0]? arg[0][1] : 0;
  a05=(a02+a04);
  a06=arg[0]? arg[0][2] : 0;
  a07=(a05+a06);
  a08=cos(a07);
  a09=(a03*a08);
  a10=(a01*a09);
  a00=(a00+a10);
  a10=sin(a02);
  a07=sin(a07);
  a11=(a10*a07);
  a12=(a01*a11);
  a00=(a00+a12);
  a12=4.0838548358213761e-01;
  a13=cos(a05);
  a14=(a13*a08);
  a15=(a12*a14);
  a00=(a00+a15);
  a05=sin(a05);
  a16=(a05*a07);
  a17=(a12*a16);
  a00=(a00+a17);
  a18=9.8366290700083714e-01;
  a19=(a03*a13);
  a20=(a18*a19);
  a00=(a00+a20);
  a20=(a10*a05);
  a21=(a18*a20);
  a00=(a00+a21);
  a21=arg[4]? arg[4][0] : 0;
  a22=20.;
  a23=arg[3]? arg[3][0] : 0;
  a24=arg[1]? arg[1][0] : 0;
  a23=(a23-a24);
  a25=(a22*a23);
  a21=(a21+a25);
  a25=100.;
  a26=arg[2]? arg[2][0] : 0;
  a26=(a26-a02);
  a02=(a25*a26);
  a21=(a21+a02);
  a02=(a00*a21);
  a27=1.7318265517954071e-01;
  a09=(a27*a09);
  a11=(a27*a11);
  a09=(a09+a11);
  a11=6.5892912098196654e-01;
  a28=(a09+a11);
  a28=(a28+a15);
  a28=(a28+a17);
  a29=4.9183145350041857e-01;
  a19=(a29*a19);
  a28=(a28+a19);
  a20=(a29*a20);
  a28=(a28+a20);
  a20=arg[4]? arg[4][1] : 0;
  a19=arg[3]? arg[3][1] : 0;
  a30=arg[1]? arg[1][1] : 0;
  a19=(a19-a30);
  a31=(a22*a19);
  a20=(a20+a31);
  a31=arg[2]? arg[2][1] : 0;
  a31=(a31-a04);
  a04=(a25*a31);
  a20=(a20+a04);
  a04=(a28*a20);
  a02=(a02+a04);
  a04=2.0419274179106880e-01;
  a14=(a04*a14);
  a09=(a09+a14);
  a16=(a04*a16);
  a09=(a09+a16);
  a32=1.3931614154363281e-01;
  a09=(a09+a32);
  a33=arg[4]? arg[4][2] : 0;
  a34=arg[3]? arg[3][2] : 0;
  a35=arg[1]? arg[1][2] : 0;
  a34=(a34-a35);
  a22=(a22*a34);
  a33=(a33+a22);
  a22=arg[2]? arg[2][2] : 0;
  a22=(a22-a06);
  a25=(a25*a22);
  a33=(a33+a25);
  a25=(a09*a33);
  a02=(a02+a25);
  a25=(a03*a24);
  a06=(a07*a25);
  a36=(a24+a30);
  a37=(a36+a35);
  a38=(a08*a37);
  a39=(a10*a38);
  a06=(a06+a39);
  a39=(a01*a06);
  a40=(a10*a24);
  a41=(a08*a40);
  a42=(a07*a37);
  a43=(a03*a42);
  a41=(a41+a43);
  a01=(a01*a41);
  a39=(a39-a01);
  a01=(a05*a36);
  a43=(a08*a01);
  a42=(a13*a42);
  a43=(a43+a42);
  a42=(a12*a43);
  a39=(a39-a42);
  a44=(a13*a36);
  a45=(a07*a44);
  a38=(a05*a38);
  a45=(a45+a38);
  a12=(a12*a45);
  a39=(a39+a12);
  a40=(a13*a40);
  a01=(a03*a01);
  a40=(a40+a01);
  a01=(a18*a40);
  a39=(a39-a01);
  a25=(a05*a25);
  a44=(a10*a44);
  a25=(a25+a44);
  a18=(a18*a25);
  a39=(a39+a18);
  a39=(a24*a39);
  a06=(a27*a06);
  a41=(a27*a41);
  a06=(a06-a41);
  a41=(a06-a42);
  a41=(a41+a12);
  a40=(a29*a40);
  a41=(a41-a40);
  a25=(a29*a25);
  a41=(a41+a25);
  a25=(a30*a41);
  a39=(a39+a25);
  a43=(a04*a43);
  a06=(a06-a43);
  a45=(a04*a45);
  a06=(a06+a45);
  a25=(a35*a06);
  a39=(a39+a25);
  a25=(a24*a37);
  a27=(a27*a25);
  a25=(a07*a27);
  a40=(a24*a36);
  a29=(a29*a40);
  a40=(a05*a29);
  a25=(a25+a40);
  a25=(a03*a25);
  a36=(a36*a37);
  a04=(a04*a36);
  a36=(a05*a04);
  a37=(a10*a27);
  a36=(a36+a37);
  a36=(a08*a36);
  a37=(a13*a04);
  a40=(a03*a27);
  a37=(a37+a40);
  a37=(a07*a37);
  a36=(a36-a37);
  a37=(a07*a04);
  a40=(a10*a29);
  a37=(a37+a40);
  a37=(a13*a37);
  a37=(a36+a37);
  a04=(a08*a04);
  a03=(a03*a29);
  a04=(a04+a03);
  a04=(a05*a04);
  a37=(a37-a04);
  a25=(a25+a37);
  a08=(a08*a27);
  a13=(a13*a29);
  a08=(a08+a13);
  a08=(a10*a08);
  a25=(a25-a08);
  a39=(a39-a25);
  a02=(a02+a39);
  a39=4.7052041509415821e+00;
  a39=(a39*a07);
  a07=1.3362581802286575e+01;
  a07=(a07*a05);
  a07=(a39+a07);
  a05=1.7967561283311078e+01;
  a05=(a05*a10);
  a05=(a07+a05);
  a02=(a02-a05);
  a05=5.0000000000000289e-01;
  a26=(a05*a26);
  a10=2.5249999999999999e+00;
  a23=(a10*a23);
  a26=(a26+a23);
  a23=(a26/a00);
  a25=(a28/a00);
  a31=(a05*a31);
  a19=(a10*a19);
  a31=(a31+a19);
  a19=(a25*a26);
  a31=(a31-a19);
  a11=(a11+a15);
  a11=(a11+a17);
  a17=casadi_sq(a25);
  a17=(a17*a00);
  a17=(a11-a17);
  a15=(a31/a17);
  a14=(a14+a16);
  a14=(a14+a32);
  a16=(a09/a00);
  a19=(a16*a25);
  a19=(a19*a00);
  a19=(a14-a19);
  a19=(a19/a17);
  a05=(a05*a22);
  a10=(a10*a34);
  a05=(a05+a10);
  a26=(a16*a26);
  a05=(a05-a26);
  a31=(a19*a31);
  a05=(a05-a31);
  a31=casadi_sq(a16);
  a31=(a31*a00);
  a31=(a32-a31);
  a00=casadi_sq(a19);
  a00=(a00*a17);
  a31=(a31-a00);
  a05=(a05/a31);
  a19=(a19*a05);
  a15=(a15-a19);
  a25=(a25*a15);
  a23=(a23-a25);
  a16=(a16*a05);
  a23=(a23-a16);
  a02=(a02+a23);
  if (res[0]!=0) res[0][0]=a02;
  a28=(a28*a21);
  a11=(a11*a20);
  a28=(a28+a11);
  a11=(a14*a33);
  a28=(a28+a11);
  a41=(a24*a41);
  a12=(a12-a42);
  a12=(a30*a12);
  a41=(a41+a12);
  a45=(a45-a43);
  a35=(a35*a45);
  a41=(a41+a35);
  a41=(a41-a37);
  a28=(a28+a41);
  a28=(a28-a07);
  a28=(a28+a15);
  if (res[0]!=0) res[0][1]=a28;
  a09=(a09*a21);
  a14=(a14*a20);
  a09=(a09+a14);
  a32=(a32*a33);
  a09=(a09+a32);
  a24=(a24*a06);
  a30=(a30*a45);
  a24=(a24+a30);
  a24=(a24-a36);
  a09=(a09+a24);
  a09=(a09-a39);
  a09=(a09+a05);
  if (res[0]!=0) res[0][2]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_hinf_torque(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_3link_hinf_torque_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_3link_hinf_torque_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_3link_hinf_torque_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_3link_hinf_torque_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_3link_hinf_torque_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int general_3link_hinf_torque_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_3link_hinf_torque_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_hinf_torque_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "q_ref";
    case 3: return "qd_ref";
    case 4: return "qdd_ref";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_3link_hinf_torque_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_hinf_torque_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_3link_hinf_torque_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_3link_hinf_torque_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_3link_hinf_torque_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


