/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) general_4link_ ## ID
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
CASADI_SYMBOL_EXPORT void general_4link_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int general_4link_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int general_4link_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {4, 1, 1};
static const casadi_int casadi_s1[3] = {4, 4, 1};

/* general_4link_mass_matrix:(q[4])->(m[4x4]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21;
  a00=1.9248997417564526e+00;
  a01=2.3742189833692753e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=cos(a02);
  a04=arg[0]? arg[0][1] : 0;
  a04=(a02+a04);
  a05=arg[0]? arg[0][2] : 0;
  a05=(a04+a05);
  a06=arg[0]? arg[0][3] : 0;
  a06=(a05+a06);
  a07=cos(a06);
  a08=(a03*a07);
  a09=(a01*a08);
  a00=(a00+a09);
  a02=sin(a02);
  a06=sin(a06);
  a09=(a02*a06);
  a01=(a01*a09);
  a00=(a00+a01);
  a01=8.5050233507883455e-01;
  a10=cos(a05);
  a11=(a03*a10);
  a12=(a01*a11);
  a00=(a00+a12);
  a05=sin(a05);
  a12=(a02*a05);
  a01=(a01*a12);
  a00=(a00+a01);
  a01=2.6534243833789972e-01;
  a13=cos(a04);
  a14=(a13*a07);
  a15=(a01*a14);
  a00=(a00+a15);
  a04=sin(a04);
  a16=(a04*a06);
  a01=(a01*a16);
  a00=(a00+a01);
  a17=9.5052042369587531e-01;
  a18=(a13*a10);
  a19=(a17*a18);
  a00=(a00+a19);
  a20=(a04*a05);
  a17=(a17*a20);
  a00=(a00+a17);
  a21=3.1621601098552488e-01;
  a10=(a10*a07);
  a07=(a21*a10);
  a00=(a00+a07);
  a05=(a05*a06);
  a21=(a21*a05);
  a00=(a00+a21);
  a06=1.2079438616219118e+00;
  a03=(a03*a13);
  a13=(a06*a03);
  a00=(a00+a13);
  a02=(a02*a04);
  a06=(a06*a02);
  a00=(a00+a06);
  if (res[0]!=0) res[0][0]=a00;
  a00=1.1871094916846377e-01;
  a08=(a00*a08);
  a00=(a00*a09);
  a08=(a08+a00);
  a00=4.2525116753941727e-01;
  a11=(a00*a11);
  a11=(a08+a11);
  a00=(a00*a12);
  a11=(a11+a00);
  a00=1.2231374170974465e+00;
  a12=(a11+a00);
  a12=(a12+a15);
  a12=(a12+a01);
  a12=(a12+a19);
  a12=(a12+a17);
  a12=(a12+a07);
  a12=(a12+a21);
  a09=6.0397193081095590e-01;
  a03=(a09*a03);
  a12=(a12+a03);
  a09=(a09*a02);
  a12=(a12+a09);
  if (res[0]!=0) res[0][1]=a12;
  a09=1.3267121916894986e-01;
  a14=(a09*a14);
  a11=(a11+a14);
  a09=(a09*a16);
  a11=(a11+a09);
  a16=4.7526021184793765e-01;
  a18=(a16*a18);
  a11=(a11+a18);
  a16=(a16*a20);
  a11=(a11+a16);
  a20=5.8950819504735974e-01;
  a11=(a11+a20);
  a11=(a11+a07);
  a11=(a11+a21);
  if (res[0]!=0) res[0][2]=a11;
  a08=(a08+a14);
  a08=(a08+a09);
  a02=1.5810800549276244e-01;
  a10=(a02*a10);
  a08=(a08+a10);
  a02=(a02*a05);
  a08=(a08+a02);
  a05=9.5128333148542188e-02;
  a08=(a08+a05);
  if (res[0]!=0) res[0][3]=a08;
  if (res[0]!=0) res[0][4]=a12;
  a00=(a00+a15);
  a00=(a00+a01);
  a00=(a00+a19);
  a00=(a00+a17);
  a00=(a00+a07);
  a00=(a00+a21);
  if (res[0]!=0) res[0][5]=a00;
  a14=(a14+a09);
  a18=(a14+a18);
  a18=(a18+a16);
  a18=(a18+a20);
  a18=(a18+a07);
  a18=(a18+a21);
  if (res[0]!=0) res[0][6]=a18;
  a14=(a14+a10);
  a14=(a14+a02);
  a14=(a14+a05);
  if (res[0]!=0) res[0][7]=a14;
  if (res[0]!=0) res[0][8]=a11;
  if (res[0]!=0) res[0][9]=a18;
  a20=(a20+a07);
  a20=(a20+a21);
  if (res[0]!=0) res[0][10]=a20;
  a10=(a10+a02);
  a10=(a10+a05);
  if (res[0]!=0) res[0][11]=a10;
  if (res[0]!=0) res[0][12]=a08;
  if (res[0]!=0) res[0][13]=a14;
  if (res[0]!=0) res[0][14]=a10;
  if (res[0]!=0) res[0][15]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_mass_matrix(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_4link_mass_matrix_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_4link_mass_matrix_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_4link_mass_matrix_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_4link_mass_matrix_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_4link_mass_matrix_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int general_4link_mass_matrix_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_4link_mass_matrix_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_mass_matrix_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_mass_matrix_name_out(casadi_int i) {
  switch (i) {
    case 0: return "m";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_mass_matrix_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_mass_matrix_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_4link_mass_matrix_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_mass_matrix_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_4link_coriolis_vector:(q[4],qd[4])->(cqd[4]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39;
  a00=arg[1]? arg[1][0] : 0;
  a01=2.3742189833692753e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=arg[0]? arg[0][1] : 0;
  a03=(a02+a03);
  a04=arg[0]? arg[0][2] : 0;
  a04=(a03+a04);
  a05=arg[0]? arg[0][3] : 0;
  a05=(a04+a05);
  a06=sin(a05);
  a07=cos(a02);
  a08=(a07*a00);
  a09=(a06*a08);
  a02=sin(a02);
  a05=cos(a05);
  a10=arg[1]? arg[1][1] : 0;
  a11=(a00+a10);
  a12=arg[1]? arg[1][2] : 0;
  a13=(a11+a12);
  a14=arg[1]? arg[1][3] : 0;
  a15=(a13+a14);
  a16=(a05*a15);
  a17=(a02*a16);
  a09=(a09+a17);
  a17=(a01*a09);
  a18=(a02*a00);
  a19=(a05*a18);
  a20=(a06*a15);
  a21=(a07*a20);
  a19=(a19+a21);
  a01=(a01*a19);
  a17=(a17-a01);
  a01=8.5050233507883455e-01;
  a21=cos(a04);
  a22=(a21*a18);
  a04=sin(a04);
  a23=(a04*a13);
  a24=(a07*a23);
  a22=(a22+a24);
  a24=(a01*a22);
  a17=(a17-a24);
  a24=(a04*a08);
  a25=(a21*a13);
  a26=(a02*a25);
  a24=(a24+a26);
  a01=(a01*a24);
  a17=(a17+a01);
  a01=2.6534243833789972e-01;
  a26=sin(a03);
  a27=(a26*a11);
  a28=(a05*a27);
  a03=cos(a03);
  a29=(a03*a20);
  a28=(a28+a29);
  a29=(a01*a28);
  a17=(a17-a29);
  a30=(a03*a11);
  a31=(a06*a30);
  a32=(a26*a16);
  a31=(a31+a32);
  a01=(a01*a31);
  a17=(a17+a01);
  a32=9.5052042369587531e-01;
  a33=(a21*a27);
  a34=(a03*a23);
  a33=(a33+a34);
  a34=(a32*a33);
  a17=(a17-a34);
  a35=(a04*a30);
  a36=(a26*a25);
  a35=(a35+a36);
  a32=(a32*a35);
  a17=(a17+a32);
  a36=3.1621601098552488e-01;
  a23=(a05*a23);
  a20=(a21*a20);
  a23=(a23+a20);
  a20=(a36*a23);
  a17=(a17-a20);
  a25=(a06*a25);
  a16=(a04*a16);
  a25=(a25+a16);
  a36=(a36*a25);
  a17=(a17+a36);
  a16=1.2079438616219118e+00;
  a18=(a03*a18);
  a27=(a07*a27);
  a18=(a18+a27);
  a27=(a16*a18);
  a17=(a17-a27);
  a08=(a26*a08);
  a30=(a02*a30);
  a08=(a08+a30);
  a16=(a16*a08);
  a17=(a17+a16);
  a17=(a00*a17);
  a16=1.1871094916846377e-01;
  a09=(a16*a09);
  a19=(a16*a19);
  a09=(a09-a19);
  a19=4.2525116753941727e-01;
  a22=(a19*a22);
  a22=(a09-a22);
  a24=(a19*a24);
  a22=(a22+a24);
  a24=(a22-a29);
  a24=(a24+a01);
  a24=(a24-a34);
  a24=(a24+a32);
  a24=(a24-a20);
  a24=(a24+a36);
  a30=6.0397193081095590e-01;
  a18=(a30*a18);
  a24=(a24-a18);
  a08=(a30*a08);
  a24=(a24+a08);
  a08=(a10*a24);
  a17=(a17+a08);
  a08=1.3267121916894986e-01;
  a28=(a08*a28);
  a22=(a22-a28);
  a31=(a08*a31);
  a22=(a22+a31);
  a18=4.7526021184793765e-01;
  a33=(a18*a33);
  a22=(a22-a33);
  a35=(a18*a35);
  a22=(a22+a35);
  a22=(a22-a20);
  a22=(a22+a36);
  a27=(a12*a22);
  a17=(a17+a27);
  a09=(a09-a28);
  a09=(a09+a31);
  a27=1.5810800549276244e-01;
  a23=(a27*a23);
  a09=(a09-a23);
  a25=(a27*a25);
  a09=(a09+a25);
  a37=(a14*a09);
  a17=(a17+a37);
  a37=(a00*a15);
  a16=(a16*a37);
  a37=(a06*a16);
  a38=(a00*a13);
  a19=(a19*a38);
  a38=(a04*a19);
  a37=(a37+a38);
  a38=(a00*a11);
  a30=(a30*a38);
  a38=(a26*a30);
  a37=(a37+a38);
  a37=(a07*a37);
  a38=(a13*a15);
  a27=(a27*a38);
  a38=(a04*a27);
  a15=(a11*a15);
  a08=(a08*a15);
  a15=(a26*a08);
  a38=(a38+a15);
  a15=(a02*a16);
  a38=(a38+a15);
  a38=(a05*a38);
  a15=(a21*a27);
  a39=(a03*a08);
  a15=(a15+a39);
  a39=(a07*a16);
  a15=(a15+a39);
  a15=(a06*a15);
  a38=(a38-a15);
  a15=(a06*a27);
  a11=(a11*a13);
  a18=(a18*a11);
  a11=(a26*a18);
  a15=(a15+a11);
  a11=(a02*a19);
  a15=(a15+a11);
  a15=(a21*a15);
  a15=(a38+a15);
  a27=(a05*a27);
  a11=(a03*a18);
  a27=(a27+a11);
  a11=(a07*a19);
  a27=(a27+a11);
  a27=(a04*a27);
  a15=(a15-a27);
  a06=(a06*a08);
  a04=(a04*a18);
  a06=(a06+a04);
  a04=(a02*a30);
  a06=(a06+a04);
  a06=(a03*a06);
  a06=(a15+a06);
  a08=(a05*a08);
  a18=(a21*a18);
  a08=(a08+a18);
  a07=(a07*a30);
  a08=(a08+a07);
  a26=(a26*a08);
  a06=(a06-a26);
  a37=(a37+a06);
  a05=(a05*a16);
  a21=(a21*a19);
  a05=(a05+a21);
  a03=(a03*a30);
  a05=(a05+a03);
  a02=(a02*a05);
  a37=(a37-a02);
  a17=(a17-a37);
  if (res[0]!=0) res[0][0]=a17;
  a24=(a00*a24);
  a01=(a01-a29);
  a01=(a01-a34);
  a01=(a01+a32);
  a01=(a01-a20);
  a01=(a01+a36);
  a01=(a10*a01);
  a24=(a24+a01);
  a31=(a31-a28);
  a33=(a31-a33);
  a33=(a33+a35);
  a33=(a33-a20);
  a33=(a33+a36);
  a35=(a12*a33);
  a24=(a24+a35);
  a31=(a31-a23);
  a31=(a31+a25);
  a35=(a14*a31);
  a24=(a24+a35);
  a24=(a24-a06);
  if (res[0]!=0) res[0][1]=a24;
  a22=(a00*a22);
  a33=(a10*a33);
  a22=(a22+a33);
  a36=(a36-a20);
  a36=(a12*a36);
  a22=(a22+a36);
  a25=(a25-a23);
  a14=(a14*a25);
  a22=(a22+a14);
  a22=(a22-a15);
  if (res[0]!=0) res[0][2]=a22;
  a00=(a00*a09);
  a10=(a10*a31);
  a00=(a00+a10);
  a12=(a12*a25);
  a00=(a00+a12);
  a00=(a00-a38);
  if (res[0]!=0) res[0][3]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_coriolis_vector(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_4link_coriolis_vector_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_4link_coriolis_vector_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_4link_coriolis_vector_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_4link_coriolis_vector_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_4link_coriolis_vector_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int general_4link_coriolis_vector_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_4link_coriolis_vector_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_coriolis_vector_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_coriolis_vector_name_out(casadi_int i) {
  switch (i) {
    case 0: return "cqd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_coriolis_vector_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_coriolis_vector_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_4link_coriolis_vector_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_coriolis_vector_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_4link_gravity:(q[4])->(g[4]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4;
  a0=3.4168770215772040e+00;
  a1=arg[0]? arg[0][0] : 0;
  a2=arg[0]? arg[0][1] : 0;
  a2=(a1+a2);
  a3=arg[0]? arg[0][2] : 0;
  a3=(a2+a3);
  a4=arg[0]? arg[0][3] : 0;
  a4=(a3+a4);
  a4=sin(a4);
  a0=(a0*a4);
  a4=1.2240075182132557e+01;
  a3=sin(a3);
  a4=(a4*a3);
  a4=(a0+a4);
  a3=1.7384224677851410e+01;
  a2=sin(a2);
  a3=(a3*a2);
  a3=(a4+a3);
  a2=2.1090930508594187e+01;
  a1=sin(a1);
  a2=(a2*a1);
  a2=(a3+a2);
  a2=(-a2);
  if (res[0]!=0) res[0][0]=a2;
  a3=(-a3);
  if (res[0]!=0) res[0][1]=a3;
  a4=(-a4);
  if (res[0]!=0) res[0][2]=a4;
  a0=(-a0);
  if (res[0]!=0) res[0][3]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_gravity(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_4link_gravity_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_4link_gravity_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_4link_gravity_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_4link_gravity_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_4link_gravity_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int general_4link_gravity_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_4link_gravity_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_gravity_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_gravity_name_out(casadi_int i) {
  switch (i) {
    case 0: return "g";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_gravity_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_gravity_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_4link_gravity_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_gravity_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_4link_inverse_dynamics:(q[4],qd[4],qdd[4])->(tau[4]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67;
  a00=1.9248997417564526e+00;
  a01=2.3742189833692753e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=cos(a02);
  a04=arg[0]? arg[0][1] : 0;
  a04=(a02+a04);
  a05=arg[0]? arg[0][2] : 0;
  a05=(a04+a05);
  a06=arg[0]? arg[0][3] : 0;
  a06=(a05+a06);
  a07=cos(a06);
  a08=(a03*a07);
  a09=(a01*a08);
  a00=(a00+a09);
  a02=sin(a02);
  a06=sin(a06);
  a09=(a02*a06);
  a10=(a01*a09);
  a00=(a00+a10);
  a10=8.5050233507883455e-01;
  a11=cos(a05);
  a12=(a03*a11);
  a13=(a10*a12);
  a00=(a00+a13);
  a05=sin(a05);
  a13=(a02*a05);
  a14=(a10*a13);
  a00=(a00+a14);
  a14=2.6534243833789972e-01;
  a15=cos(a04);
  a16=(a15*a07);
  a17=(a14*a16);
  a00=(a00+a17);
  a04=sin(a04);
  a18=(a04*a06);
  a19=(a14*a18);
  a00=(a00+a19);
  a20=9.5052042369587531e-01;
  a21=(a15*a11);
  a22=(a20*a21);
  a00=(a00+a22);
  a23=(a04*a05);
  a24=(a20*a23);
  a00=(a00+a24);
  a25=3.1621601098552488e-01;
  a26=(a11*a07);
  a27=(a25*a26);
  a00=(a00+a27);
  a28=(a05*a06);
  a29=(a25*a28);
  a00=(a00+a29);
  a30=1.2079438616219118e+00;
  a31=(a03*a15);
  a32=(a30*a31);
  a00=(a00+a32);
  a32=(a02*a04);
  a33=(a30*a32);
  a00=(a00+a33);
  a33=arg[2]? arg[2][0] : 0;
  a00=(a00*a33);
  a34=1.1871094916846377e-01;
  a08=(a34*a08);
  a09=(a34*a09);
  a08=(a08+a09);
  a09=4.2525116753941727e-01;
  a12=(a09*a12);
  a12=(a08+a12);
  a13=(a09*a13);
  a12=(a12+a13);
  a13=1.2231374170974465e+00;
  a35=(a12+a13);
  a35=(a35+a17);
  a35=(a35+a19);
  a35=(a35+a22);
  a35=(a35+a24);
  a35=(a35+a27);
  a35=(a35+a29);
  a36=6.0397193081095590e-01;
  a31=(a36*a31);
  a35=(a35+a31);
  a32=(a36*a32);
  a35=(a35+a32);
  a32=arg[2]? arg[2][1] : 0;
  a31=(a35*a32);
  a00=(a00+a31);
  a31=1.3267121916894986e-01;
  a16=(a31*a16);
  a12=(a12+a16);
  a18=(a31*a18);
  a12=(a12+a18);
  a37=4.7526021184793765e-01;
  a21=(a37*a21);
  a12=(a12+a21);
  a23=(a37*a23);
  a12=(a12+a23);
  a38=5.8950819504735974e-01;
  a12=(a12+a38);
  a12=(a12+a27);
  a12=(a12+a29);
  a39=arg[2]? arg[2][2] : 0;
  a40=(a12*a39);
  a00=(a00+a40);
  a08=(a08+a16);
  a08=(a08+a18);
  a40=1.5810800549276244e-01;
  a26=(a40*a26);
  a08=(a08+a26);
  a28=(a40*a28);
  a08=(a08+a28);
  a41=9.5128333148542188e-02;
  a08=(a08+a41);
  a42=arg[2]? arg[2][3] : 0;
  a43=(a08*a42);
  a00=(a00+a43);
  a43=arg[1]? arg[1][0] : 0;
  a44=(a03*a43);
  a45=(a06*a44);
  a46=arg[1]? arg[1][1] : 0;
  a47=(a43+a46);
  a48=arg[1]? arg[1][2] : 0;
  a49=(a47+a48);
  a50=arg[1]? arg[1][3] : 0;
  a51=(a49+a50);
  a52=(a07*a51);
  a53=(a02*a52);
  a45=(a45+a53);
  a53=(a01*a45);
  a54=(a02*a43);
  a55=(a07*a54);
  a56=(a06*a51);
  a57=(a03*a56);
  a55=(a55+a57);
  a01=(a01*a55);
  a53=(a53-a01);
  a01=(a11*a54);
  a57=(a05*a49);
  a58=(a03*a57);
  a01=(a01+a58);
  a58=(a10*a01);
  a53=(a53-a58);
  a58=(a05*a44);
  a59=(a11*a49);
  a60=(a02*a59);
  a58=(a58+a60);
  a10=(a10*a58);
  a53=(a53+a10);
  a10=(a04*a47);
  a60=(a07*a10);
  a61=(a15*a56);
  a60=(a60+a61);
  a61=(a14*a60);
  a53=(a53-a61);
  a62=(a15*a47);
  a63=(a06*a62);
  a64=(a04*a52);
  a63=(a63+a64);
  a14=(a14*a63);
  a53=(a53+a14);
  a64=(a11*a10);
  a65=(a15*a57);
  a64=(a64+a65);
  a65=(a20*a64);
  a53=(a53-a65);
  a66=(a05*a62);
  a67=(a04*a59);
  a66=(a66+a67);
  a20=(a20*a66);
  a53=(a53+a20);
  a57=(a07*a57);
  a56=(a11*a56);
  a57=(a57+a56);
  a56=(a25*a57);
  a53=(a53-a56);
  a59=(a06*a59);
  a52=(a05*a52);
  a59=(a59+a52);
  a25=(a25*a59);
  a53=(a53+a25);
  a54=(a15*a54);
  a10=(a03*a10);
  a54=(a54+a10);
  a10=(a30*a54);
  a53=(a53-a10);
  a44=(a04*a44);
  a62=(a02*a62);
  a44=(a44+a62);
  a30=(a30*a44);
  a53=(a53+a30);
  a53=(a43*a53);
  a45=(a34*a45);
  a55=(a34*a55);
  a45=(a45-a55);
  a01=(a09*a01);
  a01=(a45-a01);
  a58=(a09*a58);
  a01=(a01+a58);
  a58=(a01-a61);
  a58=(a58+a14);
  a58=(a58-a65);
  a58=(a58+a20);
  a58=(a58-a56);
  a58=(a58+a25);
  a54=(a36*a54);
  a58=(a58-a54);
  a44=(a36*a44);
  a58=(a58+a44);
  a44=(a46*a58);
  a53=(a53+a44);
  a60=(a31*a60);
  a01=(a01-a60);
  a63=(a31*a63);
  a01=(a01+a63);
  a64=(a37*a64);
  a01=(a01-a64);
  a66=(a37*a66);
  a01=(a01+a66);
  a01=(a01-a56);
  a01=(a01+a25);
  a44=(a48*a01);
  a53=(a53+a44);
  a45=(a45-a60);
  a45=(a45+a63);
  a57=(a40*a57);
  a45=(a45-a57);
  a59=(a40*a59);
  a45=(a45+a59);
  a44=(a50*a45);
  a53=(a53+a44);
  a44=(a43*a51);
  a34=(a34*a44);
  a44=(a06*a34);
  a54=(a43*a49);
  a09=(a09*a54);
  a54=(a05*a09);
  a44=(a44+a54);
  a54=(a43*a47);
  a36=(a36*a54);
  a54=(a04*a36);
  a44=(a44+a54);
  a44=(a03*a44);
  a54=(a49*a51);
  a40=(a40*a54);
  a54=(a05*a40);
  a51=(a47*a51);
  a31=(a31*a51);
  a51=(a04*a31);
  a54=(a54+a51);
  a51=(a02*a34);
  a54=(a54+a51);
  a54=(a07*a54);
  a51=(a11*a40);
  a55=(a15*a31);
  a51=(a51+a55);
  a55=(a03*a34);
  a51=(a51+a55);
  a51=(a06*a51);
  a54=(a54-a51);
  a51=(a06*a40);
  a47=(a47*a49);
  a37=(a37*a47);
  a47=(a04*a37);
  a51=(a51+a47);
  a47=(a02*a09);
  a51=(a51+a47);
  a51=(a11*a51);
  a51=(a54+a51);
  a40=(a07*a40);
  a47=(a15*a37);
  a40=(a40+a47);
  a47=(a03*a09);
  a40=(a40+a47);
  a40=(a05*a40);
  a51=(a51-a40);
  a40=(a06*a31);
  a47=(a05*a37);
  a40=(a40+a47);
  a47=(a02*a36);
  a40=(a40+a47);
  a40=(a15*a40);
  a40=(a51+a40);
  a31=(a07*a31);
  a37=(a11*a37);
  a31=(a31+a37);
  a03=(a03*a36);
  a31=(a31+a03);
  a31=(a04*a31);
  a40=(a40-a31);
  a44=(a44+a40);
  a07=(a07*a34);
  a11=(a11*a09);
  a07=(a07+a11);
  a15=(a15*a36);
  a07=(a07+a15);
  a07=(a02*a07);
  a44=(a44-a07);
  a53=(a53-a44);
  a00=(a00+a53);
  a53=3.4168770215772040e+00;
  a53=(a53*a06);
  a06=1.2240075182132557e+01;
  a06=(a06*a05);
  a06=(a53+a06);
  a05=1.7384224677851410e+01;
  a05=(a05*a04);
  a05=(a06+a05);
  a04=2.1090930508594187e+01;
  a04=(a04*a02);
  a04=(a05+a04);
  a00=(a00-a04);
  if (res[0]!=0) res[0][0]=a00;
  a35=(a35*a33);
  a13=(a13+a17);
  a13=(a13+a19);
  a13=(a13+a22);
  a13=(a13+a24);
  a13=(a13+a27);
  a13=(a13+a29);
  a13=(a13*a32);
  a35=(a35+a13);
  a16=(a16+a18);
  a21=(a16+a21);
  a21=(a21+a23);
  a21=(a21+a38);
  a21=(a21+a27);
  a21=(a21+a29);
  a23=(a21*a39);
  a35=(a35+a23);
  a16=(a16+a26);
  a16=(a16+a28);
  a16=(a16+a41);
  a23=(a16*a42);
  a35=(a35+a23);
  a58=(a43*a58);
  a14=(a14-a61);
  a14=(a14-a65);
  a14=(a14+a20);
  a14=(a14-a56);
  a14=(a14+a25);
  a14=(a46*a14);
  a58=(a58+a14);
  a63=(a63-a60);
  a64=(a63-a64);
  a64=(a64+a66);
  a64=(a64-a56);
  a64=(a64+a25);
  a66=(a48*a64);
  a58=(a58+a66);
  a63=(a63-a57);
  a63=(a63+a59);
  a66=(a50*a63);
  a58=(a58+a66);
  a58=(a58-a40);
  a35=(a35+a58);
  a35=(a35-a05);
  if (res[0]!=0) res[0][1]=a35;
  a12=(a12*a33);
  a21=(a21*a32);
  a12=(a12+a21);
  a38=(a38+a27);
  a38=(a38+a29);
  a38=(a38*a39);
  a12=(a12+a38);
  a26=(a26+a28);
  a26=(a26+a41);
  a28=(a26*a42);
  a12=(a12+a28);
  a01=(a43*a01);
  a64=(a46*a64);
  a01=(a01+a64);
  a25=(a25-a56);
  a25=(a48*a25);
  a01=(a01+a25);
  a59=(a59-a57);
  a50=(a50*a59);
  a01=(a01+a50);
  a01=(a01-a51);
  a12=(a12+a01);
  a12=(a12-a06);
  if (res[0]!=0) res[0][2]=a12;
  a08=(a08*a33);
  a16=(a16*a32);
  a08=(a08+a16);
  a26=(a26*a39);
  a08=(a08+a26);
  a41=(a41*a42);
  a08=(a08+a41);
  a43=(a43*a45);
  a46=(a46*a63);
  a43=(a43+a46);
  a48=(a48*a59);
  a43=(a43+a48);
  a43=(a43-a54);
  a08=(a08+a43);
  a08=(a08-a53);
  if (res[0]!=0) res[0][3]=a08;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_inverse_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_4link_inverse_dynamics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_4link_inverse_dynamics_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_4link_inverse_dynamics_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_4link_inverse_dynamics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_4link_inverse_dynamics_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int general_4link_inverse_dynamics_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_4link_inverse_dynamics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_inverse_dynamics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "qdd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_inverse_dynamics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_inverse_dynamics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_inverse_dynamics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_4link_inverse_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_inverse_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_4link_forward_dynamics:(q[4],qd[4],tau[4])->(qdd[4]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54;
  a00=arg[2]? arg[2][0] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=2.3742189833692753e-01;
  a03=arg[0]? arg[0][0] : 0;
  a04=arg[0]? arg[0][1] : 0;
  a04=(a03+a04);
  a05=arg[0]? arg[0][2] : 0;
  a05=(a04+a05);
  a06=arg[0]? arg[0][3] : 0;
  a06=(a05+a06);
  a07=sin(a06);
  a08=cos(a03);
  a09=(a08*a01);
  a10=(a07*a09);
  a03=sin(a03);
  a06=cos(a06);
  a11=arg[1]? arg[1][1] : 0;
  a12=(a01+a11);
  a13=arg[1]? arg[1][2] : 0;
  a14=(a12+a13);
  a15=arg[1]? arg[1][3] : 0;
  a16=(a14+a15);
  a17=(a06*a16);
  a18=(a03*a17);
  a10=(a10+a18);
  a18=(a02*a10);
  a19=(a03*a01);
  a20=(a06*a19);
  a21=(a07*a16);
  a22=(a08*a21);
  a20=(a20+a22);
  a22=(a02*a20);
  a18=(a18-a22);
  a22=8.5050233507883455e-01;
  a23=cos(a05);
  a24=(a23*a19);
  a05=sin(a05);
  a25=(a05*a14);
  a26=(a08*a25);
  a24=(a24+a26);
  a26=(a22*a24);
  a18=(a18-a26);
  a26=(a05*a09);
  a27=(a23*a14);
  a28=(a03*a27);
  a26=(a26+a28);
  a28=(a22*a26);
  a18=(a18+a28);
  a28=2.6534243833789972e-01;
  a29=sin(a04);
  a30=(a29*a12);
  a31=(a06*a30);
  a04=cos(a04);
  a32=(a04*a21);
  a31=(a31+a32);
  a32=(a28*a31);
  a18=(a18-a32);
  a33=(a04*a12);
  a34=(a07*a33);
  a35=(a29*a17);
  a34=(a34+a35);
  a35=(a28*a34);
  a18=(a18+a35);
  a36=9.5052042369587531e-01;
  a37=(a23*a30);
  a38=(a04*a25);
  a37=(a37+a38);
  a38=(a36*a37);
  a18=(a18-a38);
  a39=(a05*a33);
  a40=(a29*a27);
  a39=(a39+a40);
  a40=(a36*a39);
  a18=(a18+a40);
  a41=3.1621601098552488e-01;
  a25=(a06*a25);
  a21=(a23*a21);
  a25=(a25+a21);
  a21=(a41*a25);
  a18=(a18-a21);
  a27=(a07*a27);
  a17=(a05*a17);
  a27=(a27+a17);
  a17=(a41*a27);
  a18=(a18+a17);
  a42=1.2079438616219118e+00;
  a19=(a04*a19);
  a30=(a08*a30);
  a19=(a19+a30);
  a30=(a42*a19);
  a18=(a18-a30);
  a09=(a29*a09);
  a33=(a03*a33);
  a09=(a09+a33);
  a33=(a42*a09);
  a18=(a18+a33);
  a18=(a01*a18);
  a33=1.1871094916846377e-01;
  a10=(a33*a10);
  a20=(a33*a20);
  a10=(a10-a20);
  a20=4.2525116753941727e-01;
  a24=(a20*a24);
  a24=(a10-a24);
  a26=(a20*a26);
  a24=(a24+a26);
  a26=(a24-a32);
  a26=(a26+a35);
  a26=(a26-a38);
  a26=(a26+a40);
  a26=(a26-a21);
  a26=(a26+a17);
  a30=6.0397193081095590e-01;
  a19=(a30*a19);
  a26=(a26-a19);
  a09=(a30*a09);
  a26=(a26+a09);
  a09=(a11*a26);
  a18=(a18+a09);
  a09=1.3267121916894986e-01;
  a31=(a09*a31);
  a24=(a24-a31);
  a34=(a09*a34);
  a24=(a24+a34);
  a19=4.7526021184793765e-01;
  a37=(a19*a37);
  a24=(a24-a37);
  a39=(a19*a39);
  a24=(a24+a39);
  a24=(a24-a21);
  a24=(a24+a17);
  a43=(a13*a24);
  a18=(a18+a43);
  a10=(a10-a31);
  a10=(a10+a34);
  a43=1.5810800549276244e-01;
  a25=(a43*a25);
  a10=(a10-a25);
  a27=(a43*a27);
  a10=(a10+a27);
  a44=(a15*a10);
  a18=(a18+a44);
  a44=(a01*a16);
  a44=(a33*a44);
  a45=(a07*a44);
  a46=(a01*a14);
  a46=(a20*a46);
  a47=(a05*a46);
  a45=(a45+a47);
  a47=(a01*a12);
  a47=(a30*a47);
  a48=(a29*a47);
  a45=(a45+a48);
  a45=(a08*a45);
  a48=(a14*a16);
  a48=(a43*a48);
  a49=(a05*a48);
  a16=(a12*a16);
  a16=(a09*a16);
  a50=(a29*a16);
  a49=(a49+a50);
  a50=(a03*a44);
  a49=(a49+a50);
  a49=(a06*a49);
  a50=(a23*a48);
  a51=(a04*a16);
  a50=(a50+a51);
  a51=(a08*a44);
  a50=(a50+a51);
  a50=(a07*a50);
  a49=(a49-a50);
  a50=(a07*a48);
  a12=(a12*a14);
  a12=(a19*a12);
  a14=(a29*a12);
  a50=(a50+a14);
  a14=(a03*a46);
  a50=(a50+a14);
  a50=(a23*a50);
  a50=(a49+a50);
  a48=(a06*a48);
  a14=(a04*a12);
  a48=(a48+a14);
  a14=(a08*a46);
  a48=(a48+a14);
  a48=(a05*a48);
  a50=(a50-a48);
  a48=(a07*a16);
  a14=(a05*a12);
  a48=(a48+a14);
  a14=(a03*a47);
  a48=(a48+a14);
  a48=(a04*a48);
  a48=(a50+a48);
  a16=(a06*a16);
  a12=(a23*a12);
  a16=(a16+a12);
  a12=(a08*a47);
  a16=(a16+a12);
  a16=(a29*a16);
  a48=(a48-a16);
  a45=(a45+a48);
  a44=(a06*a44);
  a46=(a23*a46);
  a44=(a44+a46);
  a47=(a04*a47);
  a44=(a44+a47);
  a44=(a03*a44);
  a45=(a45-a44);
  a18=(a18-a45);
  a00=(a00-a18);
  a18=3.4168770215772040e+00;
  a18=(a18*a07);
  a45=1.2240075182132557e+01;
  a45=(a45*a05);
  a45=(a18+a45);
  a44=1.7384224677851410e+01;
  a44=(a44*a29);
  a44=(a45+a44);
  a47=2.1090930508594187e+01;
  a47=(a47*a03);
  a47=(a44+a47);
  a00=(a00+a47);
  a47=1.9248997417564526e+00;
  a46=(a08*a06);
  a16=(a02*a46);
  a47=(a47+a16);
  a16=(a03*a07);
  a02=(a02*a16);
  a47=(a47+a02);
  a02=(a08*a23);
  a12=(a22*a02);
  a47=(a47+a12);
  a12=(a03*a05);
  a22=(a22*a12);
  a47=(a47+a22);
  a22=(a04*a06);
  a14=(a28*a22);
  a47=(a47+a14);
  a51=(a29*a07);
  a28=(a28*a51);
  a47=(a47+a28);
  a52=(a04*a23);
  a53=(a36*a52);
  a47=(a47+a53);
  a54=(a29*a05);
  a36=(a36*a54);
  a47=(a47+a36);
  a23=(a23*a06);
  a06=(a41*a23);
  a47=(a47+a06);
  a05=(a05*a07);
  a41=(a41*a05);
  a47=(a47+a41);
  a08=(a08*a04);
  a04=(a42*a08);
  a47=(a47+a04);
  a03=(a03*a29);
  a42=(a42*a03);
  a47=(a47+a42);
  a42=(a00/a47);
  a46=(a33*a46);
  a33=(a33*a16);
  a46=(a46+a33);
  a02=(a20*a02);
  a02=(a46+a02);
  a20=(a20*a12);
  a02=(a02+a20);
  a20=1.2231374170974465e+00;
  a12=(a02+a20);
  a12=(a12+a14);
  a12=(a12+a28);
  a12=(a12+a53);
  a12=(a12+a36);
  a12=(a12+a06);
  a12=(a12+a41);
  a08=(a30*a08);
  a12=(a12+a08);
  a30=(a30*a03);
  a12=(a12+a30);
  a12=(a12/a47);
  a30=arg[2]? arg[2][1] : 0;
  a26=(a01*a26);
  a35=(a35-a32);
  a35=(a35-a38);
  a35=(a35+a40);
  a35=(a35-a21);
  a35=(a35+a17);
  a35=(a11*a35);
  a26=(a26+a35);
  a34=(a34-a31);
  a37=(a34-a37);
  a37=(a37+a39);
  a37=(a37-a21);
  a37=(a37+a17);
  a39=(a13*a37);
  a26=(a26+a39);
  a34=(a34-a25);
  a34=(a34+a27);
  a39=(a15*a34);
  a26=(a26+a39);
  a26=(a26-a48);
  a30=(a30-a26);
  a30=(a30+a44);
  a44=(a12*a00);
  a30=(a30-a44);
  a20=(a20+a14);
  a20=(a20+a28);
  a20=(a20+a53);
  a20=(a20+a36);
  a20=(a20+a06);
  a20=(a20+a41);
  a36=casadi_sq(a12);
  a36=(a36*a47);
  a20=(a20-a36);
  a36=(a30/a20);
  a22=(a09*a22);
  a09=(a09*a51);
  a51=(a22+a09);
  a52=(a19*a52);
  a53=(a51+a52);
  a19=(a19*a54);
  a53=(a53+a19);
  a54=5.8950819504735974e-01;
  a53=(a53+a54);
  a53=(a53+a06);
  a53=(a53+a41);
  a02=(a02+a22);
  a02=(a02+a09);
  a02=(a02+a52);
  a02=(a02+a19);
  a02=(a02+a54);
  a02=(a02+a06);
  a02=(a02+a41);
  a02=(a02/a47);
  a19=(a02*a12);
  a19=(a19*a47);
  a53=(a53-a19);
  a53=(a53/a20);
  a19=arg[2]? arg[2][2] : 0;
  a24=(a01*a24);
  a37=(a11*a37);
  a24=(a24+a37);
  a17=(a17-a21);
  a17=(a13*a17);
  a24=(a24+a17);
  a27=(a27-a25);
  a15=(a15*a27);
  a24=(a24+a15);
  a24=(a24-a50);
  a19=(a19-a24);
  a19=(a19+a45);
  a45=(a02*a00);
  a19=(a19-a45);
  a45=(a53*a30);
  a19=(a19-a45);
  a54=(a54+a06);
  a54=(a54+a41);
  a41=casadi_sq(a02);
  a41=(a41*a47);
  a54=(a54-a41);
  a41=casadi_sq(a53);
  a41=(a41*a20);
  a54=(a54-a41);
  a41=(a19/a54);
  a23=(a43*a23);
  a43=(a43*a05);
  a05=(a23+a43);
  a06=9.5128333148542188e-02;
  a05=(a05+a06);
  a46=(a46+a22);
  a46=(a46+a09);
  a46=(a46+a23);
  a46=(a46+a43);
  a46=(a46+a06);
  a46=(a46/a47);
  a09=(a46*a02);
  a09=(a09*a47);
  a05=(a05-a09);
  a51=(a51+a23);
  a51=(a51+a43);
  a51=(a51+a06);
  a43=(a46*a12);
  a43=(a43*a47);
  a51=(a51-a43);
  a51=(a51/a20);
  a43=(a51*a53);
  a43=(a43*a20);
  a05=(a05-a43);
  a05=(a05/a54);
  a43=arg[2]? arg[2][3] : 0;
  a01=(a01*a10);
  a11=(a11*a34);
  a01=(a01+a11);
  a13=(a13*a27);
  a01=(a01+a13);
  a01=(a01-a49);
  a43=(a43-a01);
  a43=(a43+a18);
  a00=(a46*a00);
  a43=(a43-a00);
  a30=(a51*a30);
  a43=(a43-a30);
  a19=(a05*a19);
  a43=(a43-a19);
  a19=casadi_sq(a46);
  a19=(a19*a47);
  a06=(a06-a19);
  a19=casadi_sq(a51);
  a19=(a19*a20);
  a06=(a06-a19);
  a19=casadi_sq(a05);
  a19=(a19*a54);
  a06=(a06-a19);
  a43=(a43/a06);
  a05=(a05*a43);
  a41=(a41-a05);
  a53=(a53*a41);
  a36=(a36-a53);
  a51=(a51*a43);
  a36=(a36-a51);
  a12=(a12*a36);
  a42=(a42-a12);
  a02=(a02*a41);
  a42=(a42-a02);
  a46=(a46*a43);
  a42=(a42-a46);
  if (res[0]!=0) res[0][0]=a42;
  if (res[0]!=0) res[0][1]=a36;
  if (res[0]!=0) res[0][2]=a41;
  if (res[0]!=0) res[0][3]=a43;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_forward_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_4link_forward_dynamics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_4link_forward_dynamics_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_4link_forward_dynamics_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_4link_forward_dynamics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_4link_forward_dynamics_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int general_4link_forward_dynamics_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_4link_forward_dynamics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_forward_dynamics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_forward_dynamics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "qdd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_forward_dynamics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_forward_dynamics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_4link_forward_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_forward_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_4link_computed_torque:(q[4],qd[4],q_ref[4],qd_ref[4],qdd_ref[4])->(tau[4]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67;
  a00=1.9248997417564526e+00;
  a01=2.3742189833692753e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=cos(a02);
  a04=arg[0]? arg[0][1] : 0;
  a05=(a02+a04);
  a06=arg[0]? arg[0][2] : 0;
  a07=(a05+a06);
  a08=arg[0]? arg[0][3] : 0;
  a09=(a07+a08);
  a10=cos(a09);
  a11=(a03*a10);
  a12=(a01*a11);
  a00=(a00+a12);
  a12=sin(a02);
  a09=sin(a09);
  a13=(a12*a09);
  a14=(a01*a13);
  a00=(a00+a14);
  a14=8.5050233507883455e-01;
  a15=cos(a07);
  a16=(a03*a15);
  a17=(a14*a16);
  a00=(a00+a17);
  a07=sin(a07);
  a17=(a12*a07);
  a18=(a14*a17);
  a00=(a00+a18);
  a18=2.6534243833789972e-01;
  a19=cos(a05);
  a20=(a19*a10);
  a21=(a18*a20);
  a00=(a00+a21);
  a05=sin(a05);
  a22=(a05*a09);
  a23=(a18*a22);
  a00=(a00+a23);
  a24=9.5052042369587531e-01;
  a25=(a19*a15);
  a26=(a24*a25);
  a00=(a00+a26);
  a27=(a05*a07);
  a28=(a24*a27);
  a00=(a00+a28);
  a29=3.1621601098552488e-01;
  a30=(a15*a10);
  a31=(a29*a30);
  a00=(a00+a31);
  a32=(a07*a09);
  a33=(a29*a32);
  a00=(a00+a33);
  a34=1.2079438616219118e+00;
  a35=(a03*a19);
  a36=(a34*a35);
  a00=(a00+a36);
  a36=(a12*a05);
  a37=(a34*a36);
  a00=(a00+a37);
  a37=arg[4]? arg[4][0] : 0;
  a38=20.;
  a39=arg[3]? arg[3][0] : 0;
  a40=arg[1]? arg[1][0] : 0;
  a39=(a39-a40);
  a39=(a38*a39);
  a37=(a37+a39);
  a39=100.;
  a41=arg[2]? arg[2][0] : 0;
  a41=(a41-a02);
  a41=(a39*a41);
  a37=(a37+a41);
  a00=(a00*a37);
  a41=1.1871094916846377e-01;
  a11=(a41*a11);
  a13=(a41*a13);
  a11=(a11+a13);
  a13=4.2525116753941727e-01;
  a16=(a13*a16);
  a16=(a11+a16);
  a17=(a13*a17);
  a16=(a16+a17);
  a17=1.2231374170974465e+00;
  a02=(a16+a17);
  a02=(a02+a21);
  a02=(a02+a23);
  a02=(a02+a26);
  a02=(a02+a28);
  a02=(a02+a31);
  a02=(a02+a33);
  a42=6.0397193081095590e-01;
  a35=(a42*a35);
  a02=(a02+a35);
  a36=(a42*a36);
  a02=(a02+a36);
  a36=arg[4]? arg[4][1] : 0;
  a35=arg[3]? arg[3][1] : 0;
  a43=arg[1]? arg[1][1] : 0;
  a35=(a35-a43);
  a35=(a38*a35);
  a36=(a36+a35);
  a35=arg[2]? arg[2][1] : 0;
  a35=(a35-a04);
  a35=(a39*a35);
  a36=(a36+a35);
  a35=(a02*a36);
  a00=(a00+a35);
  a35=1.3267121916894986e-01;
  a20=(a35*a20);
  a16=(a16+a20);
  a22=(a35*a22);
  a16=(a16+a22);
  a04=4.7526021184793765e-01;
  a25=(a04*a25);
  a16=(a16+a25);
  a27=(a04*a27);
  a16=(a16+a27);
  a44=5.8950819504735974e-01;
  a16=(a16+a44);
  a16=(a16+a31);
  a16=(a16+a33);
  a45=arg[4]? arg[4][2] : 0;
  a46=arg[3]? arg[3][2] : 0;
  a47=arg[1]? arg[1][2] : 0;
  a46=(a46-a47);
  a46=(a38*a46);
  a45=(a45+a46);
  a46=arg[2]? arg[2][2] : 0;
  a46=(a46-a06);
  a46=(a39*a46);
  a45=(a45+a46);
  a46=(a16*a45);
  a00=(a00+a46);
  a11=(a11+a20);
  a11=(a11+a22);
  a46=1.5810800549276244e-01;
  a30=(a46*a30);
  a11=(a11+a30);
  a32=(a46*a32);
  a11=(a11+a32);
  a06=9.5128333148542188e-02;
  a11=(a11+a06);
  a48=arg[4]? arg[4][3] : 0;
  a49=arg[3]? arg[3][3] : 0;
  a50=arg[1]? arg[1][3] : 0;
  a49=(a49-a50);
  a38=(a38*a49);
  a48=(a48+a38);
  a38=arg[2]? arg[2][3] : 0;
  a38=(a38-a08);
  a39=(a39*a38);
  a48=(a48+a39);
  a39=(a11*a48);
  a00=(a00+a39);
  a39=(a03*a40);
  a38=(a09*a39);
  a08=(a40+a43);
  a49=(a08+a47);
  a51=(a49+a50);
  a52=(a10*a51);
  a53=(a12*a52);
  a38=(a38+a53);
  a53=(a01*a38);
  a54=(a12*a40);
  a55=(a10*a54);
  a56=(a09*a51);
  a57=(a03*a56);
  a55=(a55+a57);
  a01=(a01*a55);
  a53=(a53-a01);
  a01=(a15*a54);
  a57=(a07*a49);
  a58=(a03*a57);
  a01=(a01+a58);
  a58=(a14*a01);
  a53=(a53-a58);
  a58=(a07*a39);
  a59=(a15*a49);
  a60=(a12*a59);
  a58=(a58+a60);
  a14=(a14*a58);
  a53=(a53+a14);
  a14=(a05*a08);
  a60=(a10*a14);
  a61=(a19*a56);
  a60=(a60+a61);
  a61=(a18*a60);
  a53=(a53-a61);
  a62=(a19*a08);
  a63=(a09*a62);
  a64=(a05*a52);
  a63=(a63+a64);
  a18=(a18*a63);
  a53=(a53+a18);
  a64=(a15*a14);
  a65=(a19*a57);
  a64=(a64+a65);
  a65=(a24*a64);
  a53=(a53-a65);
  a66=(a07*a62);
  a67=(a05*a59);
  a66=(a66+a67);
  a24=(a24*a66);
  a53=(a53+a24);
  a57=(a10*a57);
  a56=(a15*a56);
  a57=(a57+a56);
  a56=(a29*a57);
  a53=(a53-a56);
  a59=(a09*a59);
  a52=(a07*a52);
  a59=(a59+a52);
  a29=(a29*a59);
  a53=(a53+a29);
  a54=(a19*a54);
  a14=(a03*a14);
  a54=(a54+a14);
  a14=(a34*a54);
  a53=(a53-a14);
  a39=(a05*a39);
  a62=(a12*a62);
  a39=(a39+a62);
  a34=(a34*a39);
  a53=(a53+a34);
  a53=(a40*a53);
  a38=(a41*a38);
  a55=(a41*a55);
  a38=(a38-a55);
  a01=(a13*a01);
  a01=(a38-a01);
  a58=(a13*a58);
  a01=(a01+a58);
  a58=(a01-a61);
  a58=(a58+a18);
  a58=(a58-a65);
  a58=(a58+a24);
  a58=(a58-a56);
  a58=(a58+a29);
  a54=(a42*a54);
  a58=(a58-a54);
  a39=(a42*a39);
  a58=(a58+a39);
  a39=(a43*a58);
  a53=(a53+a39);
  a60=(a35*a60);
  a01=(a01-a60);
  a63=(a35*a63);
  a01=(a01+a63);
  a64=(a04*a64);
  a01=(a01-a64);
  a66=(a04*a66);
  a01=(a01+a66);
  a01=(a01-a56);
  a01=(a01+a29);
  a39=(a47*a01);
  a53=(a53+a39);
  a38=(a38-a60);
  a38=(a38+a63);
  a57=(a46*a57);
  a38=(a38-a57);
  a59=(a46*a59);
  a38=(a38+a59);
  a39=(a50*a38);
  a53=(a53+a39);
  a39=(a40*a51);
  a41=(a41*a39);
  a39=(a09*a41);
  a54=(a40*a49);
  a13=(a13*a54);
  a54=(a07*a13);
  a39=(a39+a54);
  a54=(a40*a08);
  a42=(a42*a54);
  a54=(a05*a42);
  a39=(a39+a54);
  a39=(a03*a39);
  a54=(a49*a51);
  a46=(a46*a54);
  a54=(a07*a46);
  a51=(a08*a51);
  a35=(a35*a51);
  a51=(a05*a35);
  a54=(a54+a51);
  a51=(a12*a41);
  a54=(a54+a51);
  a54=(a10*a54);
  a51=(a15*a46);
  a55=(a19*a35);
  a51=(a51+a55);
  a55=(a03*a41);
  a51=(a51+a55);
  a51=(a09*a51);
  a54=(a54-a51);
  a51=(a09*a46);
  a08=(a08*a49);
  a04=(a04*a08);
  a08=(a05*a04);
  a51=(a51+a08);
  a08=(a12*a13);
  a51=(a51+a08);
  a51=(a15*a51);
  a51=(a54+a51);
  a46=(a10*a46);
  a08=(a19*a04);
  a46=(a46+a08);
  a08=(a03*a13);
  a46=(a46+a08);
  a46=(a07*a46);
  a51=(a51-a46);
  a46=(a09*a35);
  a08=(a07*a04);
  a46=(a46+a08);
  a08=(a12*a42);
  a46=(a46+a08);
  a46=(a19*a46);
  a46=(a51+a46);
  a35=(a10*a35);
  a04=(a15*a04);
  a35=(a35+a04);
  a03=(a03*a42);
  a35=(a35+a03);
  a35=(a05*a35);
  a46=(a46-a35);
  a39=(a39+a46);
  a10=(a10*a41);
  a15=(a15*a13);
  a10=(a10+a15);
  a19=(a19*a42);
  a10=(a10+a19);
  a10=(a12*a10);
  a39=(a39-a10);
  a53=(a53-a39);
  a00=(a00+a53);
  a53=3.4168770215772040e+00;
  a53=(a53*a09);
  a09=1.2240075182132557e+01;
  a09=(a09*a07);
  a09=(a53+a09);
  a07=1.7384224677851410e+01;
  a07=(a07*a05);
  a07=(a09+a07);
  a05=2.1090930508594187e+01;
  a05=(a05*a12);
  a05=(a07+a05);
  a00=(a00-a05);
  if (res[0]!=0) res[0][0]=a00;
  a02=(a02*a37);
  a17=(a17+a21);
  a17=(a17+a23);
  a17=(a17+a26);
  a17=(a17+a28);
  a17=(a17+a31);
  a17=(a17+a33);
  a17=(a17*a36);
  a02=(a02+a17);
  a20=(a20+a22);
  a25=(a20+a25);
  a25=(a25+a27);
  a25=(a25+a44);
  a25=(a25+a31);
  a25=(a25+a33);
  a27=(a25*a45);
  a02=(a02+a27);
  a20=(a20+a30);
  a20=(a20+a32);
  a20=(a20+a06);
  a27=(a20*a48);
  a02=(a02+a27);
  a58=(a40*a58);
  a18=(a18-a61);
  a18=(a18-a65);
  a18=(a18+a24);
  a18=(a18-a56);
  a18=(a18+a29);
  a18=(a43*a18);
  a58=(a58+a18);
  a63=(a63-a60);
  a64=(a63-a64);
  a64=(a64+a66);
  a64=(a64-a56);
  a64=(a64+a29);
  a66=(a47*a64);
  a58=(a58+a66);
  a63=(a63-a57);
  a63=(a63+a59);
  a66=(a50*a63);
  a58=(a58+a66);
  a58=(a58-a46);
  a02=(a02+a58);
  a02=(a02-a07);
  if (res[0]!=0) res[0][1]=a02;
  a16=(a16*a37);
  a25=(a25*a36);
  a16=(a16+a25);
  a44=(a44+a31);
  a44=(a44+a33);
  a44=(a44*a45);
  a16=(a16+a44);
  a30=(a30+a32);
  a30=(a30+a06);
  a32=(a30*a48);
  a16=(a16+a32);
  a01=(a40*a01);
  a64=(a43*a64);
  a01=(a01+a64);
  a29=(a29-a56);
  a29=(a47*a29);
  a01=(a01+a29);
  a59=(a59-a57);
  a50=(a50*a59);
  a01=(a01+a50);
  a01=(a01-a51);
  a16=(a16+a01);
  a16=(a16-a09);
  if (res[0]!=0) res[0][2]=a16;
  a11=(a11*a37);
  a20=(a20*a36);
  a11=(a11+a20);
  a30=(a30*a45);
  a11=(a11+a30);
  a06=(a06*a48);
  a11=(a11+a06);
  a40=(a40*a38);
  a43=(a43*a63);
  a40=(a40+a43);
  a47=(a47*a59);
  a40=(a40+a47);
  a40=(a40-a54);
  a11=(a11+a40);
  a11=(a11-a53);
  if (res[0]!=0) res[0][3]=a11;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_computed_torque(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_4link_computed_torque_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_4link_computed_torque_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_4link_computed_torque_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_4link_computed_torque_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_4link_computed_torque_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int general_4link_computed_torque_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_4link_computed_torque_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_computed_torque_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "q_ref";
    case 3: return "qd_ref";
    case 4: return "qdd_ref";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_computed_torque_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_computed_torque_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_computed_torque_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_4link_computed_torque_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_computed_torque_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_4link_hinf_torque:(q[4],qd[4],q_ref[4],qd_ref[4],qdd_ref[4])->(tau[4]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76;
  a00=1.9248997417564526e+00;
  a01=2.3742189833692753e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=cos(a02);
  a04=arg[0]? arg[0][1] : 0;
  a05=(a02+a04);
  a06=arg[0]? arg[0][2] : 0;
  a07=(a05+a06);
  a08=arg[0]? arg[0][3] : 0;
  a09=(a07+a08);
  a10=cos(a09);
  a11=(a03*a10);
  a12=(a01*a11);
  a00=(a00+a12);
  a12=sin(a02);
  a09=sin(a09);
  a13=(a12*a09);
  a14=(a01*a13);
  a00=(a00+a14);
  a14=8.5050233507883455e-01;
  a15=cos(a07);
  a16=(a03*a15);
  a17=(a14*a16);
  a00=(a00+a17);
  a07=sin(a07);
  a17=(a12*a07);
  a18=(a14*a17);
  a00=(a00+a18);
  a18=2.6534243833789972e-01;
  a19=cos(a05);
  a20=(a19*a10);
  a21=(a18*a20);
  a00=(a00+a21);
  a05=sin(a05);
  a22=(a05*a09);
  a23=(a18*a22);
  a00=(a00+a23);
  a24=9.5052042369587531e-01;
  a25=(a19*a15);
  a26=(a24*a25);
  a00=(a00+a26);
  a27=(a05*a07);
  a28=(a24*a27);
  a00=(a00+a28);
  a29=3.1621601098552488e-01;
  a30=(a15*a10);
  a31=(a29*a30);
  a00=(a00+a31);
  a32=(a07*a09);
  a33=(a29*a32);
  a00=(a00+a33);
  a34=1.2079438616219118e+00;
  a35=(a03*a19);
  a36=(a34*a35);
  a00=(a00+a36);
  a36=(a12*a05);
  a37=(a34*a36);
  a00=(a00+a37);
  a37=arg[4]? arg[4][0] : 0;
  a38=20.;
  a39=arg[3]? arg[3][0] : 0;
  a40=arg[1]? arg[1][0] : 0;
  a39=(a39-a40);
  a41=(a38*a39);
  a37=(a37+a41);
  a41=100.;
  a42=arg[2]? arg[2][0] : 0;
  a42=(a42-a02);
  a02=(a41*a42);
  a37=(a37+a02);
  a02=(a00*a37);
  a43=1.1871094916846377e-01;
  a11=(a43*a11);
  a13=(a43*a13);
  a11=(a11+a13);
  a13=4.2525116753941727e-01;
  a16=(a13*a16);
  a16=(a11+a16);
  a17=(a13*a17);
  a16=(a16+a17);
  a17=1.2231374170974465e+00;
  a44=(a16+a17);
  a44=(a44+a21);
  a44=(a44+a23);
  a44=(a44+a26);
  a44=(a44+a28);
  a44=(a44+a31);
  a44=(a44+a33);
  a45=6.0397193081095590e-01;
  a35=(a45*a35);
  a44=(a44+a35);
  a36=(a45*a36);
  a44=(a44+a36);
  a36=arg[4]? arg[4][1] : 0;
  a35=arg[3]? arg[3][1] : 0;
  a46=arg[1]? arg[1][1] : 0;
  a35=(a35-a46);
  a47=(a38*a35);
  a36=(a36+a47);
  a47=arg[2]? arg[2][1] : 0;
  a47=(a47-a04);
  a04=(a41*a47);
  a36=(a36+a04);
  a04=(a44*a36);
  a02=(a02+a04);
  a04=1.3267121916894986e-01;
  a20=(a04*a20);
  a16=(a16+a20);
  a22=(a04*a22);
  a16=(a16+a22);
  a48=4.7526021184793765e-01;
  a25=(a48*a25);
  a16=(a16+a25);
  a27=(a48*a27);
  a16=(a16+a27);
  a49=5.8950819504735974e-01;
  a16=(a16+a49);
  a16=(a16+a31);
  a16=(a16+a33);
  a50=arg[4]? arg[4][2] : 0;
  a51=arg[3]? arg[3][2] : 0;
  a52=arg[1]? arg[1][2] : 0;
  a51=(a51-a52);
  a53=(a38*a51);
  a50=(a50+a53);
  a53=arg[2]? arg[2][2] : 0;
  a53=(a53-a06);
  a06=(a41*a53);
  a50=(a50+a06);
  a06=(a16*a50);
  a02=(a02+a06);
  a11=(a11+a20);
  a11=(a11+a22);
  a06=1.5810800549276244e-01;
  a30=(a06*a30);
  a11=(a11+a30);
  a32=(a06*a32);
  a11=(a11+a32);
  a54=9.5128333148542188e-02;
  a11=(a11+a54);
  a55=arg[4]? arg[4][3] : 0;
  a56=arg[3]? arg[3][3] : 0;
  a57=arg[1]? arg[1][3] : 0;
  a56=(a56-a57);
  a38=(a38*a56);
  a55=(a55+a38);
  a38=arg[2]? arg[2][3] : 0;
  a38=(a38-a08);
  a41=(a41*a38);
  a55=(a55+a41);
  a41=(a11*a55);
  a02=(a02+a41);
  a41=(a03*a40);
  a08=(a09*a41);
  a58=(a40+a46);
  a59=(a58+a52);
  a60=(a59+a57);
  a61=(a10*a60);
  a62=(a12*a61);
  a08=(a08+a62);
  a62=(a01*a08);
  a63=(a12*a40);
  a64=(a10*a63);
  a65=(a09*a60);
  a66=(a03*a65);
  a64=(a64+a66);
  a01=(a01*a64);
  a62=(a62-a01);
  a01=(a15*a63);
  a66=(a07*a59);
  a67=(a03*a66);
  a01=(a01+a67);
  a67=(a14*a01);
  a62=(a62-a67);
  a67=(a07*a41);
  a68=(a15*a59);
  a69=(a12*a68);
  a67=(a67+a69);
  a14=(a14*a67);
  a62=(a62+a14);
  a14=(a05*a58);
  a69=(a10*a14);
  a70=(a19*a65);
  a69=(a69+a70);
  a70=(a18*a69);
  a62=(a62-a70);
  a71=(a19*a58);
  a72=(a09*a71);
  a73=(a05*a61);
  a72=(a72+a73);
  a18=(a18*a72);
  a62=(a62+a18);
  a73=(a15*a14);
  a74=(a19*a66);
  a73=(a73+a74);
  a74=(a24*a73);
  a62=(a62-a74);
  a75=(a07*a71);
  a76=(a05*a68);
  a75=(a75+a76);
  a24=(a24*a75);
  a62=(a62+a24);
  a66=(a10*a66);
  a65=(a15*a65);
  a66=(a66+a65);
  a65=(a29*a66);
  a62=(a62-a65);
  a68=(a09*a68);
  a61=(a07*a61);
  a68=(a68+a61);
  a29=(a29*a68);
  a62=(a62+a29);
  a63=(a19*a63);
  a14=(a03*a14);
  a63=(a63+a14);
  a14=(a34*a63);
  a62=(a62-a14);
  a41=(a05*a41);
  a71=(a12*a71);
  a41=(a41+a71);
  a34=(a34*a41);
  a62=(a62+a34);
  a62=(a40*a62);
  a08=(a43*a08);
  a64=(a43*a64);
  a08=(a08-a64);
  a01=(a13*a01);
  a01=(a08-a01);
  a67=(a13*a67);
  a01=(a01+a67);
  a67=(a01-a70);
  a67=(a67+a18);
  a67=(a67-a74);
  a67=(a67+a24);
  a67=(a67-a65);
  a67=(a67+a29);
  a63=(a45*a63);
  a67=(a67-a63);
  a41=(a45*a41);
  a67=(a67+a41);
  a41=(a46*a67);
  a62=(a62+a41);
  a69=(a04*a69);
  a01=(a01-a69);
  a72=(a04*a72);
  a01=(a01+a72);
  a73=(a48*a73);
  a01=(a01-a73);
  a75=(a48*a75);
  a01=(a01+a75);
  a01=(a01-a65);
  a01=(a01+a29);
  a41=(a52*a01);
  a62=(a62+a41);
  a08=(a08-a69);
  a08=(a08+a72);
  a66=(a06*a66);
  a08=(a08-a66);
  a68=(a06*a68);
  a08=(a08+a68);
  a41=(a57*a08);
  a62=(a62+a41);
  a41=(a40*a60);
  a43=(a43*a41);
  a41=(a09*a43);
  a63=(a40*a59);
  a13=(a13*a63);
  a63=(a07*a13);
  a41=(a41+a63);
  a63=(a40*a58);
  a45=(a45*a63);
  a63=(a05*a45);
  a41=(a41+a63);
  a41=(a03*a41);
  a63=(a59*a60);
  a06=(a06*a63);
  a63=(a07*a06);
  a60=(a58*a60);
  a04=(a04*a60);
  a60=(a05*a04);
  a63=(a63+a60);
  a60=(a12*a43);
  a63=(a63+a60);
  a63=(a10*a63);
  a60=(a15*a06);
  a64=(a19*a04);
  a60=(a60+a64);
  a64=(a03*a43);
  a60=(a60+a64);
  a60=(a09*a60);
  a63=(a63-a60);
  a60=(a09*a06);
  a58=(a58*a59);
  a48=(a48*a58);
  a58=(a05*a48);
  a60=(a60+a58);
  a58=(a12*a13);
  a60=(a60+a58);
  a60=(a15*a60);
  a60=(a63+a60);
  a06=(a10*a06);
  a58=(a19*a48);
  a06=(a06+a58);
  a58=(a03*a13);
  a06=(a06+a58);
  a06=(a07*a06);
  a60=(a60-a06);
  a06=(a09*a04);
  a58=(a07*a48);
  a06=(a06+a58);
  a58=(a12*a45);
  a06=(a06+a58);
  a06=(a19*a06);
  a06=(a60+a06);
  a04=(a10*a04);
  a48=(a15*a48);
  a04=(a04+a48);
  a03=(a03*a45);
  a04=(a04+a03);
  a04=(a05*a04);
  a06=(a06-a04);
  a41=(a41+a06);
  a10=(a10*a43);
  a15=(a15*a13);
  a10=(a10+a15);
  a19=(a19*a45);
  a10=(a10+a19);
  a10=(a12*a10);
  a41=(a41-a10);
  a62=(a62-a41);
  a02=(a02+a62);
  a62=3.4168770215772040e+00;
  a62=(a62*a09);
  a09=1.2240075182132557e+01;
  a09=(a09*a07);
  a09=(a62+a09);
  a07=1.7384224677851410e+01;
  a07=(a07*a05);
  a07=(a09+a07);
  a05=2.1090930508594187e+01;
  a05=(a05*a12);
  a05=(a07+a05);
  a02=(a02-a05);
  a05=5.0000000000000289e-01;
  a42=(a05*a42);
  a12=2.5249999999999999e+00;
  a39=(a12*a39);
  a42=(a42+a39);
  a39=(a42/a00);
  a41=(a44/a00);
  a47=(a05*a47);
  a35=(a12*a35);
  a47=(a47+a35);
  a35=(a41*a42);
  a47=(a47-a35);
  a17=(a17+a21);
  a17=(a17+a23);
  a17=(a17+a26);
  a17=(a17+a28);
  a17=(a17+a31);
  a17=(a17+a33);
  a28=casadi_sq(a41);
  a28=(a28*a00);
  a28=(a17-a28);
  a26=(a47/a28);
  a20=(a20+a22);
  a25=(a20+a25);
  a25=(a25+a27);
  a25=(a25+a49);
  a25=(a25+a31);
  a25=(a25+a33);
  a27=(a16/a00);
  a22=(a27*a41);
  a22=(a22*a00);
  a22=(a25-a22);
  a22=(a22/a28);
  a53=(a05*a53);
  a51=(a12*a51);
  a53=(a53+a51);
  a51=(a27*a42);
  a53=(a53-a51);
  a51=(a22*a47);
  a53=(a53-a51);
  a49=(a49+a31);
  a49=(a49+a33);
  a33=casadi_sq(a27);
  a33=(a33*a00);
  a33=(a49-a33);
  a31=casadi_sq(a22);
  a31=(a31*a28);
  a33=(a33-a31);
  a31=(a53/a33);
  a51=(a30+a32);
  a51=(a51+a54);
  a23=(a11/a00);
  a21=(a23*a27);
  a21=(a21*a00);
  a21=(a51-a21);
  a20=(a20+a30);
  a20=(a20+a32);
  a20=(a20+a54);
  a32=(a23*a41);
  a32=(a32*a00);
  a32=(a20-a32);
  a32=(a32/a28);
  a30=(a32*a22);
  a30=(a30*a28);
  a21=(a21-a30);
  a21=(a21/a33);
  a05=(a05*a38);
  a12=(a12*a56);
  a05=(a05+a12);
  a42=(a23*a42);
  a05=(a05-a42);
  a47=(a32*a47);
  a05=(a05-a47);
  a53=(a21*a53);
  a05=(a05-a53);
  a53=casadi_sq(a23);
  a53=(a53*a00);
  a53=(a54-a53);
  a00=casadi_sq(a32);
  a00=(a00*a28);
  a53=(a53-a00);
  a00=casadi_sq(a21);
  a00=(a00*a33);
  a53=(a53-a00);
  a05=(a05/a53);
  a21=(a21*a05);
  a31=(a31-a21);
  a22=(a22*a31);
  a26=(a26-a22);
  a32=(a32*a05);
  a26=(a26-a32);
  a41=(a41*a26);
  a39=(a39-a41);
  a27=(a27*a31);
  a39=(a39-a27);
  a23=(a23*a05);
  a39=(a39-a23);
  a02=(a02+a39);
  if (res[0]!=0) res[0][0]=a02;
  a44=(a44*a37);
  a17=(a17*a36);
  a44=(a44+a17);
  a17=(a25*a50);
  a44=(a44+a17);
  a17=(a20*a55);
  a44=(a44+a17);
  a67=(a40*a67);
  a18=(a18-a70);
  a18=(a18-a74);
  a18=(a18+a24);
  a18=(a18-a65);
  a18=(a18+a29);
  a18=(a46*a18);
  a67=(a67+a18);
  a72=(a72-a69);
  a73=(a72-a73);
  a73=(a73+a75);
  a73=(a73-a65);
  a73=(a73+a29);
  a75=(a52*a73);
  a67=(a67+a75);
  a72=(a72-a66);
  a72=(a72+a68);
  a75=(a57*a72);
  a67=(a67+a75);
  a67=(a67-a06);
  a44=(a44+a67);
  a44=(a44-a07);
  a44=(a44+a26);
  if (res[0]!=0) res[0][1]=a44;
  a16=(a16*a37);
  a25=(a25*a36);
  a16=(a16+a25);
  a49=(a49*a50);
  a16=(a16+a49);
  a49=(a51*a55);
  a16=(a16+a49);
  a01=(a40*a01);
  a73=(a46*a73);
  a01=(a01+a73);
  a29=(a29-a65);
  a29=(a52*a29);
  a01=(a01+a29);
  a68=(a68-a66);
  a57=(a57*a68);
  a01=(a01+a57);
  a01=(a01-a60);
  a16=(a16+a01);
  a16=(a16-a09);
  a16=(a16+a31);
  if (res[0]!=0) res[0][2]=a16;
  a11=(a11*a37);
  a20=(a20*a36);
  a11=(a11+a20);
  a51=(a51*a50);
  a11=(a11+a51);
  a54=(a54*a55);
  a11=(a11+a54);
  a40=(a40*a08);
  a46=(a46*a72);
  a40=(a40+a46);
  a52=(a52*a68);
  a40=(a40+a52);
  a40=(a40-a63);
  a11=(a11+a40);
  a11=(a11-a62);
  a11=(a11+a05);
  if (res[0]!=0) res[0][3]=a11;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_hinf_torque(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_4link_hinf_torque_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_4link_hinf_torque_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_4link_hinf_torque_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_4link_hinf_torque_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_4link_hinf_torque_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int general_4link_hinf_torque_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_4link_hinf_torque_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_hinf_torque_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "q_ref";
    case 3: return "qd_ref";
    case 4: return "qdd_ref";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_4link_hinf_torque_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_hinf_torque_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_4link_hinf_torque_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_4link_hinf_torque_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_4link_hinf_torque_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


