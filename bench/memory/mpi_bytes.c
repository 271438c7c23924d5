/* Counts the bytes each rank hands to MPI, by call, through the MPI profiling interface: preload it
   (mpirun -x LD_PRELOAD=.../libmpi_bytes.so) and every rank writes its totals at MPI_Finalize to
   $MPI_BYTES_OUT.<rank> (or stderr). Collectives count this rank's send buffer (an allreduce its
   count once, an allgatherv what the rank receives, an alltoall(v) what it sends), point-to-point
   calls what is sent. Used by bench/memory/run.sh to measure the bytes communicated a step. */

#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

enum { ALLREDUCE, ALLGATHER, ALLGATHERV, ALLTOALL, ALLTOALLV, SENDRECV, SEND, BCAST, NKIND };
static const char *names[NKIND] = {"allreduce", "allgather", "allgatherv", "alltoall",
                                   "alltoallv", "sendrecv",  "send",       "bcast"};
static double bytes[NKIND];
static long calls[NKIND];

static void count(int kind, double n, MPI_Datatype type)
{
  int size;
  PMPI_Type_size(type, &size);
  bytes[kind] += n * size;
  calls[kind]++;
}

int MPI_Allreduce(const void *s, void *r, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c)
{
  count(ALLREDUCE, n, t);
  return PMPI_Allreduce(s, r, n, t, op, c);
}

int MPI_Allgather(const void *s, int sn, MPI_Datatype st, void *r, int rn, MPI_Datatype rt,
                  MPI_Comm c)
{
  int p;
  PMPI_Comm_size(c, &p);
  count(ALLGATHER, (double) rn * p, rt);
  return PMPI_Allgather(s, sn, st, r, rn, rt, c);
}

int MPI_Allgatherv(const void *s, int sn, MPI_Datatype st, void *r, const int *rn, const int *d,
                   MPI_Datatype rt, MPI_Comm c)
{
  int p;
  PMPI_Comm_size(c, &p);
  double total = 0;
  for (int i = 0; i < p; i++) total += rn[i];
  count(ALLGATHERV, total, rt);
  return PMPI_Allgatherv(s, sn, st, r, rn, d, rt, c);
}

int MPI_Alltoall(const void *s, int sn, MPI_Datatype st, void *r, int rn, MPI_Datatype rt,
                 MPI_Comm c)
{
  int p;
  PMPI_Comm_size(c, &p);
  count(ALLTOALL, (double) sn * p, st);
  return PMPI_Alltoall(s, sn, st, r, rn, rt, c);
}

int MPI_Alltoallv(const void *s, const int *sn, const int *sd, MPI_Datatype st, void *r,
                  const int *rn, const int *rd, MPI_Datatype rt, MPI_Comm c)
{
  int p;
  PMPI_Comm_size(c, &p);
  double total = 0;
  for (int i = 0; i < p; i++) total += sn[i];
  count(ALLTOALLV, total, st);
  return PMPI_Alltoallv(s, sn, sd, st, r, rn, rd, rt, c);
}

int MPI_Sendrecv(const void *s, int sn, MPI_Datatype st, int dest, int stag, void *r, int rn,
                 MPI_Datatype rt, int src, int rtag, MPI_Comm c, MPI_Status *status)
{
  count(SENDRECV, sn, st);
  return PMPI_Sendrecv(s, sn, st, dest, stag, r, rn, rt, src, rtag, c, status);
}

int MPI_Send(const void *s, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c)
{
  count(SEND, n, t);
  return PMPI_Send(s, n, t, dest, tag, c);
}

int MPI_Isend(const void *s, int n, MPI_Datatype t, int dest, int tag, MPI_Comm c, MPI_Request *q)
{
  count(SEND, n, t);
  return PMPI_Isend(s, n, t, dest, tag, c, q);
}

int MPI_Bcast(void *b, int n, MPI_Datatype t, int root, MPI_Comm c)
{
  count(BCAST, n, t);
  return PMPI_Bcast(b, n, t, root, c);
}

int MPI_Finalize(void)
{
  int me;
  PMPI_Comm_rank(MPI_COMM_WORLD, &me);
  const char *prefix = getenv("MPI_BYTES_OUT");
  FILE *out = stderr;
  if (prefix) {
    char path[4096];
    snprintf(path, sizeof(path), "%s.%d", prefix, me);
    out = fopen(path, "w");
    if (!out) out = stderr;
  }
  for (int k = 0; k < NKIND; k++) fprintf(out, "%s %ld %.0f\n", names[k], calls[k], bytes[k]);
  if (out != stderr) fclose(out);
  return PMPI_Finalize();
}
